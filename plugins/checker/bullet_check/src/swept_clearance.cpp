#include "swept_clearance.hpp"

#include <graspbench/error.hpp>

#include <BulletCollision/CollisionShapes/btTriangleShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpa2.h>

#include <algorithm>
#include <string>

namespace graspbench::bullet_check {

std::vector<btVector3> swept_box_corners(const btVector3& half_extents_m, const btTransform& T_world_box,
                                         const btVector3& travel_world_m) {
  std::vector<btVector3> corners;
  corners.reserve(16);
  for (int end = 0; end < 2; ++end) {
    for (int k = 0; k < 8; ++k) {
      const btVector3 c_box((k & 1 ? 1 : -1) * half_extents_m.x(), (k & 2 ? 1 : -1) * half_extents_m.y(),
                            (k & 4 ? 1 : -1) * half_extents_m.z());
      corners.push_back(T_world_box * c_box + (end ? travel_world_m : btVector3(0, 0, 0)));
    }
  }
  return corners;
}

namespace {

/// Euclidean distance between two axis-aligned boxes (0 when they overlap): a lower bound of the
/// distance between any shapes inside them.
btScalar box_gap(const btVector3& a_min, const btVector3& a_max, const btVector3& b_min, const btVector3& b_max) {
  btVector3 d(0, 0, 0);
  for (int i = 0; i < 3; ++i) d[i] = std::max({btScalar(0), b_min[i] - a_max[i], a_min[i] - b_max[i]});
  return d.length();
}

/// A hull with its own (sharp) vertices: margin 0, local box recomputed after the margin is set.
btConvexHullShape sharp_hull(const std::vector<btVector3>& points) {
  btConvexHullShape hull;
  for (const auto& p : points) hull.addPoint(p, false);
  hull.setMargin(0);
  hull.recalcLocalAabb();
  return hull;
}

/// The running minimum of one hull's distance to the shapes it is shown.
class ClearanceSearch {
 public:
  ClearanceSearch(const std::vector<btVector3>& points_world, double search_m)
      : points_(points_world), hull_(sharp_hull(points_world)), best_(btScalar(search_m)) {
    hull_min_ = hull_max_ = points_world.front();
    for (const auto& p : points_world) {
      hull_min_.setMin(p);
      hull_max_.setMax(p);
    }
  }

  double best() const { return best_; }

  void visit(const btCollisionShape* shape, const btTransform& T_world_shape) {
    btVector3 lo, hi;
    shape->getAabb(T_world_shape, lo, hi);
    if (box_gap(hull_min_, hull_max_, lo, hi) >= best_) return;
    if (shape->getShapeType() == BOX_SHAPE_PROXYTYPE) {
      measure_box(static_cast<const btBoxShape*>(shape), T_world_shape);
    } else if (shape->isCompound()) {
      const auto* compound = static_cast<const btCompoundShape*>(shape);
      for (int i = 0; i < compound->getNumChildShapes(); ++i) {
        visit(compound->getChildShape(i), T_world_shape * compound->getChildTransform(i));
      }
    } else if (shape->isConvex()) {
      measure(static_cast<const btConvexShape*>(shape), T_world_shape);
    } else if (shape->isConcave()) {
      measure_triangles(static_cast<const btConcaveShape*>(shape), T_world_shape);
    } else {
      throw Error("swept clearance: cannot measure a shape of Bullet type " + std::to_string(shape->getShapeType()));
    }
  }

 private:
  /// The distance from the hull to a convex shape (margin included) as the gap between their
  /// supports along the separating direction GJK finds between their cores: for any unit n,
  /// min_B n.b - max_A n.a is at most the distance, and equals it along the closest points'
  /// direction. (btGjkPairDetector's own distance overshot by 1 mm for a box 4 cm above a plate,
  /// its face-parallel closest features stopping it early; a lower bound cannot overshoot.) When
  /// the cores overlap: EPA's depth with the margins, or 0 if it gives none.
  void measure(const btConvexShape* shape, const btTransform& T_world_shape) {
    btGjkEpaSolver2::sResults r;
    const btVector3 guess = T_world_shape.getOrigin() - 0.5 * (hull_min_ + hull_max_);
    btScalar d = 0;
    if (btGjkEpaSolver2::Distance(&hull_, btTransform::getIdentity(), shape, T_world_shape, guess, r)) {
      const btVector3 n = r.witnesses[1] - r.witnesses[0];  // hull -> shape
      if (n.length2() > btScalar(0)) d = support_gap(shape, T_world_shape, n.normalized());
    } else if (btGjkEpaSolver2::Penetration(&hull_, btTransform::getIdentity(), shape, T_world_shape, guess, r)) {
      d = std::min(btScalar(0), r.distance);
    }
    best_ = std::min(best_, d);
  }

  /// min over the shape of n.b minus max over the hull of n.a, supports with margins [m].
  btScalar support_gap(const btConvexShape* shape, const btTransform& T_world_shape, const btVector3& n) const {
    const btVector3 a = hull_.localGetSupportingVertex(n);
    const btVector3 b = T_world_shape(shape->localGetSupportingVertex(T_world_shape.getBasis().transpose() * -n));
    return n.dot(b) - n.dot(a);
  }

  /// A box as its sharp outer box: the face-clipping contacts see its corners, not GJK's rounded ones.
  void measure_box(const btBoxShape* box, const btTransform& T_world_box) {
    const btVector3 h = box->getHalfExtentsWithMargin();
    const btConvexHullShape corners = sharp_hull(swept_box_corners(h, btTransform::getIdentity(), btVector3(0, 0, 0)));
    measure(&corners, T_world_box);
  }

  /// Every triangle whose box comes within the best distance so far of the hull's box, each
  /// rounded by the mesh's margin as Bullet's narrowphase sees it.
  void measure_triangles(const btConcaveShape* mesh, const btTransform& T_world_mesh) {
    const btTransform T_mesh_world = T_world_mesh.inverse();
    btVector3 lo = T_mesh_world * points_.front(), hi = lo;
    for (const auto& p : points_) {
      lo.setMin(T_mesh_world * p);
      hi.setMax(T_mesh_world * p);
    }
    const btVector3 pad(best_, best_, best_);
    struct Triangles : btTriangleCallback {
      ClearanceSearch* search;
      const btTransform* T;
      btScalar margin;
      void processTriangle(btVector3* v, int, int) override {
        btTriangleShape tri(v[0], v[1], v[2]);
        tri.setMargin(margin);
        search->visit(&tri, *T);
      }
    } triangles;
    triangles.search = this;
    triangles.T = &T_world_mesh;
    triangles.margin = mesh->getMargin();
    mesh->processAllTriangles(&triangles, lo - pad, hi + pad);
  }

  const std::vector<btVector3>& points_;
  btConvexHullShape hull_;
  btScalar best_;
  btVector3 hull_min_, hull_max_;
};

}  // namespace

double hull_clearance_m(const std::vector<btVector3>& points_world, const std::vector<ClearanceObstacle>& obstacles,
                        double search_m) {
  if (points_world.empty()) throw Error("swept clearance: no hull points");
  ClearanceSearch search(points_world, search_m);
  for (const auto& o : obstacles) search.visit(o.shape, o.T_world_shape);
  return search.best();
}

ClearPrefix clear_prefix(const std::function<double(double)>& margin_m, double max_travel_m, double resolution_m) {
  ClearPrefix out;
  double lo = 0.0, hi = max_travel_m;  // lo proved clear (or 0), hi not proved
  auto test = [&](double s) {
    ++out.tests;
    return margin_m(s);
  };
  const double m0 = test(0.0);
  if (m0 < 0) return out;
  lo = std::min(hi, m0);
  while (hi - lo > resolution_m) {
    const double s = 0.5 * (lo + hi);
    const double m = test(s);
    if (m >= 0) {
      lo = std::min(hi, s + m);
    } else {
      hi = s;
    }
  }
  out.travel_m = lo;
  return out;
}

}  // namespace graspbench::bullet_check
