#include "separated_pairs.hpp"

#include <BulletCollision/CollisionDispatch/btActivatingCollisionAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>

#include <algorithm>
#include <limits>
#include <new>

namespace graspbench::bullet_check {

HullPoints hull_points(const btConvexHullShape& hull) {
  HullPoints out;
  out.points = hull.getUnscaledPoints();
  out.count = hull.getNumPoints();
  const btScalar big = std::numeric_limits<btScalar>::max();
  out.lo.setValue(big, big, big);
  out.hi = -out.lo;
  for (int i = 0; i < out.count; ++i) {
    out.lo.setMin(out.points[i]);
    out.hi.setMax(out.points[i]);
  }
  return out;
}

namespace {

/// The gap along the box's axes and the hull's bounding-box axes, between the box and the hull's
/// bounding box: |R| projects each box's half size on the other's axes.
btScalar bounding_box_gap_m(const btVector3& half_extents_m, const HullPoints& hull, btScalar hull_margin_m,
                            const btTransform& T_box_hull) {
  const btMatrix3x3 R_abs = T_box_hull.getBasis().absolute();
  const btVector3 centre_hull = 0.5 * (hull.lo + hull.hi);
  const btVector3 half_hull = 0.5 * (hull.hi - hull.lo) + btVector3(hull_margin_m, hull_margin_m, hull_margin_m);
  const btVector3 hull_centre_box_frame = T_box_hull * centre_hull;
  const btVector3 box_centre_hull_frame = T_box_hull.invXform(btVector3(0, 0, 0));
  btScalar gap = -std::numeric_limits<btScalar>::max();
  for (int k = 0; k < 3; ++k) {
    const btScalar box_axis_reach = half_extents_m[k] + R_abs[k].dot(half_hull);
    gap = std::max(gap, btFabs(hull_centre_box_frame[k]) - box_axis_reach);
    const btScalar hull_axis_reach = half_hull[k] + R_abs[0][k] * half_extents_m[0] +
                                     R_abs[1][k] * half_extents_m[1] + R_abs[2][k] * half_extents_m[2];
    gap = std::max(gap, btFabs(box_centre_hull_frame[k] - centre_hull[k]) - hull_axis_reach);
  }
  return gap;
}

/// The gap along the box's axis `k` between the box and the hull's points: the box's face as the
/// separating feature, which is what a finger face beside a piece needs.
btScalar box_face_gap_m(const btVector3& half_extents_m, const HullPoints& hull, btScalar hull_margin_m,
                        const btTransform& T_box_hull, int k) {
  const btVector3 row = T_box_hull.getBasis()[k];
  const btScalar offset = T_box_hull.getOrigin()[k];
  btScalar lo = std::numeric_limits<btScalar>::max(), hi = -lo;
  for (int i = 0; i < hull.count; ++i) {
    const btScalar p = row.dot(hull.points[i]) + offset;
    lo = std::min(lo, p);
    hi = std::max(hi, p);
  }
  return std::max(lo - hull_margin_m - half_extents_m[k], -half_extents_m[k] - hi - hull_margin_m);
}

}  // namespace

btScalar box_hull_separation_m(const btVector3& half_extents_m, const HullPoints& hull, btScalar hull_margin_m,
                               const btTransform& T_box_hull) {
  btScalar gap = bounding_box_gap_m(half_extents_m, hull, hull_margin_m, T_box_hull);
  for (int k = 0; k < 3; ++k) gap = std::max(gap, box_face_gap_m(half_extents_m, hull, hull_margin_m, T_box_hull, k));
  return gap;
}

bool box_hull_apart(const btVector3& half_extents_m, const HullPoints& hull, btScalar hull_margin_m,
                    const btTransform& T_box_hull, btScalar gap_m) {
  if (bounding_box_gap_m(half_extents_m, hull, hull_margin_m, T_box_hull) > gap_m) return true;
  // The box's axes in the order of the hull centre's lead beyond the face: the likeliest first.
  const btVector3 centre = T_box_hull * (0.5 * (hull.lo + hull.hi));
  btVector3 lead(btFabs(centre[0]) - half_extents_m[0], btFabs(centre[1]) - half_extents_m[1],
                 btFabs(centre[2]) - half_extents_m[2]);
  for (int n = 0; n < 3; ++n) {
    const int k = lead.maxAxis();
    if (box_face_gap_m(half_extents_m, hull, hull_margin_m, T_box_hull, k) > gap_m) return true;
    lead[k] = -std::numeric_limits<btScalar>::max();
  }
  return false;
}

namespace {

const btVector3 kUnitScale(1, 1, 1);
// Float rounding of the bound (1e-7 of the metre-sized coordinates) is far below this: a pair is
// skipped only when it is clearly beyond GJK's reach, never at its edge.
constexpr btScalar kRoundingGuard_m = 1e-5f;

/// One box-hull pair: Bullet's algorithm, not run while a separating axis proves it apart and
/// its manifold is empty.
class SeparatedPairAlgorithm : public btActivatingCollisionAlgorithm {
 public:
  SeparatedPairAlgorithm(const btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* w0,
                         const btCollisionObjectWrapper* w1, bool box_first, btCollisionAlgorithm* bullet,
                         SeparatedPairCounts& counts)
      : btActivatingCollisionAlgorithm(ci, w0, w1), box_first_(box_first), bullet_(bullet), counts_(counts) {}

  ~SeparatedPairAlgorithm() override {
    bullet_->~btCollisionAlgorithm();
    m_dispatcher->freeCollisionAlgorithm(bullet_);
  }

  void processCollision(const btCollisionObjectWrapper* w0, const btCollisionObjectWrapper* w1,
                        const btDispatcherInfo& info, btManifoldResult* result) override {
    if (!tested_ || !manifolds_empty()) {
      ++counts_.held;
    } else if (proved_apart(w0, w1, result)) {
      ++counts_.skipped;
      return;
    } else {
      ++counts_.unproved;
    }
    tested_ = true;
    bullet_->processCollision(w0, w1, info, result);
  }

  btScalar calculateTimeOfImpact(btCollisionObject* b0, btCollisionObject* b1, const btDispatcherInfo& info,
                                 btManifoldResult* result) override {
    return bullet_->calculateTimeOfImpact(b0, b1, info, result);
  }

  void getAllContactManifolds(btManifoldArray& manifolds) override { bullet_->getAllContactManifolds(manifolds); }

 private:
  bool manifolds_empty() {
    manifolds_.resize(0);
    bullet_->getAllContactManifolds(manifolds_);
    if (manifolds_.size() == 0) return false;  // none made yet: let Bullet make it
    for (int i = 0; i < manifolds_.size(); ++i)
      if (manifolds_[i]->getNumContacts() > 0) return false;
    return true;
  }

  /// Apart by more than the manifold's breaking threshold, as Bullet measures the pair. With both
  /// shapes polyhedral, btConvexConvexAlgorithm adds GJK's point at the distance from the box to
  /// the hull's points without the hull's margin (and clips only below 0); otherwise GJK's point
  /// is at the distance between the margin-grown shapes.
  bool proved_apart(const btCollisionObjectWrapper* w0, const btCollisionObjectWrapper* w1,
                    const btManifoldResult* result) {
    const btCollisionObjectWrapper* box = box_first_ ? w0 : w1;
    const btCollisionObjectWrapper* hull = box_first_ ? w1 : w0;
    const auto* hull_shape = static_cast<const btConvexHullShape*>(hull->getCollisionShape());
    if (hull_shape->getLocalScaling() != kUnitScale) return false;
    if (!hull_points_.points) hull_points_ = hull_points(*hull_shape);
    const auto* box_shape = static_cast<const btBoxShape*>(box->getCollisionShape());
    const btScalar threshold = manifolds_[0]->getContactBreakingThreshold() + result->m_closestPointDistanceThreshold;
    const btTransform T_box_hull = box->getWorldTransform().inverseTimes(hull->getWorldTransform());
    const bool polyhedral = box_shape->getConvexPolyhedron() && hull_shape->getConvexPolyhedron();
    const btScalar hull_margin_m = polyhedral ? btScalar(0) : hull_shape->getMargin();
    return box_hull_apart(box_shape->getHalfExtentsWithMargin(), hull_points_, hull_margin_m, T_box_hull,
                          threshold + kRoundingGuard_m);
  }

  bool box_first_;
  btCollisionAlgorithm* bullet_;
  SeparatedPairCounts& counts_;
  bool tested_ = false;
  btManifoldArray manifolds_;
  HullPoints hull_points_;  // the pair's hull never changes: its bounds are found once
};

}  // namespace

struct SeparatedPairs::CreateFunc : btCollisionAlgorithmCreateFunc {
  CreateFunc(btCollisionAlgorithmCreateFunc* bullet, bool box_first, SeparatedPairCounts& counts)
      : bullet(bullet), box_first(box_first), counts(counts) {}
  btCollisionAlgorithmCreateFunc* bullet;
  bool box_first;
  SeparatedPairCounts& counts;

  btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                 const btCollisionObjectWrapper* w0,
                                                 const btCollisionObjectWrapper* w1) override {
    btCollisionAlgorithm* algorithm = bullet->CreateCollisionAlgorithm(ci, w0, w1);
    void* memory = ci.m_dispatcher1->allocateCollisionAlgorithm(sizeof(SeparatedPairAlgorithm));
    return new (memory) SeparatedPairAlgorithm(ci, w0, w1, box_first, algorithm, counts);
  }
};

SeparatedPairs::SeparatedPairs(btCollisionDispatcher& dispatcher, btCollisionConfiguration& config)
    : counts_(std::make_unique<SeparatedPairCounts>()) {
  box_hull_ = std::make_unique<CreateFunc>(
      config.getCollisionAlgorithmCreateFunc(BOX_SHAPE_PROXYTYPE, CONVEX_HULL_SHAPE_PROXYTYPE), true, *counts_);
  hull_box_ = std::make_unique<CreateFunc>(
      config.getCollisionAlgorithmCreateFunc(CONVEX_HULL_SHAPE_PROXYTYPE, BOX_SHAPE_PROXYTYPE), false, *counts_);
  dispatcher.registerCollisionCreateFunc(BOX_SHAPE_PROXYTYPE, CONVEX_HULL_SHAPE_PROXYTYPE, box_hull_.get());
  dispatcher.registerCollisionCreateFunc(CONVEX_HULL_SHAPE_PROXYTYPE, BOX_SHAPE_PROXYTYPE, hull_box_.get());
}

SeparatedPairs::~SeparatedPairs() = default;

btCollisionAlgorithmCreateFunc* SeparatedPairs::box_hull() const { return box_hull_.get(); }
btCollisionAlgorithmCreateFunc* SeparatedPairs::hull_box() const { return hull_box_.get(); }
const SeparatedPairCounts& SeparatedPairs::counts() const { return *counts_; }

}  // namespace graspbench::bullet_check
