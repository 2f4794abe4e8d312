#include "table_contact.hpp"

#include <BulletCollision/CollisionDispatch/btActivatingCollisionAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionShapes/btConvexPolyhedron.h>
#include <BulletCollision/NarrowPhaseCollision/btPolyhedralContactClipping.h>

#include <limits>
#include <new>

namespace graspbench::bullet_check {
namespace {

const btConvexPolyhedron* polyhedron(const btCollisionShape* shape) {
  if (!shape->isPolyhedral()) return nullptr;
  return static_cast<const btPolyhedralConvexShape*>(shape)->getConvexPolyhedron();
}

/// One hull-table pair: the half-space test while the hull is over the top face's interior,
/// Bullet's algorithm (made on first need, sharing the manifold) anywhere else.
class TableAlgorithm : public btActivatingCollisionAlgorithm {
 public:
  TableAlgorithm(const btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* w0,
                 const btCollisionObjectWrapper* w1, bool table_first, btCollisionAlgorithmCreateFunc* bullet,
                 btScalar edge_guard_m, TableContactCounts& counts)
      : btActivatingCollisionAlgorithm(ci, w0, w1),
        table_first_(table_first),
        bullet_create_(bullet),
        edge_guard_m_(edge_guard_m),
        counts_(counts) {}

  ~TableAlgorithm() override {
    if (bullet_) {
      bullet_->~btCollisionAlgorithm();
      m_dispatcher->freeCollisionAlgorithm(bullet_);
    }
    if (manifold_) m_dispatcher->releaseManifold(manifold_);
  }

  void processCollision(const btCollisionObjectWrapper* w0, const btCollisionObjectWrapper* w1,
                        const btDispatcherInfo& info, btManifoldResult* result) override {
    if (!manifold_) manifold_ = m_dispatcher->getNewManifold(w0->getCollisionObject(), w1->getCollisionObject());
    result->setPersistentManifold(manifold_);
    if (!half_space_contact(w0, w1, result)) {
      ++counts_.bullet;
      bullet_algorithm(w0, w1)->processCollision(w0, w1, info, result);
    } else {
      ++counts_.half_space;
    }
    result->refreshContactPoints();
  }

  btScalar calculateTimeOfImpact(btCollisionObject*, btCollisionObject*, const btDispatcherInfo&,
                                 btManifoldResult*) override {
    return btScalar(1);  // discrete world: never asked
  }

  void getAllContactManifolds(btManifoldArray& manifolds) override {
    if (manifold_) manifolds.push_back(manifold_);
  }

 private:
  btCollisionAlgorithm* bullet_algorithm(const btCollisionObjectWrapper* w0, const btCollisionObjectWrapper* w1) {
    if (!bullet_) {
      btCollisionAlgorithmConstructionInfo ci(m_dispatcher, 1);
      ci.m_manifold = manifold_;
      bullet_ = bullet_create_->CreateCollisionAlgorithm(ci, w0, w1);
    }
    return bullet_;
  }

  /// What Bullet's hull-hull path does (btConvexConvexAlgorithm with polyhedral features), with
  /// the top face's normal for GJK's: one point at the nearest vertex at the cores' distance, and
  /// when the cores overlap, the hull's face clipped against the top. False (nothing added)
  /// when the hull is not over the interior of the top face.
  bool half_space_contact(const btCollisionObjectWrapper* w0, const btCollisionObjectWrapper* w1,
                          btManifoldResult* result) {
    const btCollisionObjectWrapper* table = table_first_ ? w0 : w1;
    const btCollisionObjectWrapper* hull = table_first_ ? w1 : w0;
    const btConvexPolyhedron* table_poly = polyhedron(table->getCollisionShape());
    const btConvexPolyhedron* hull_poly = polyhedron(hull->getCollisionShape());
    if (!table_poly || !hull_poly) return false;
    const btVector3 half = static_cast<const btBoxShape*>(table->getCollisionShape())->getHalfExtentsWithMargin();
    const btTransform T_table_hull = table->getWorldTransform().inverseTimes(hull->getWorldTransform());
    const btScalar x_max = half.x() - edge_guard_m_, y_max = half.y() - edge_guard_m_;
    btScalar z_min = std::numeric_limits<btScalar>::max();
    btVector3 lowest_table(0, 0, 0);
    for (int i = 0; i < hull_poly->m_vertices.size(); ++i) {
      const btVector3 p = T_table_hull * hull_poly->m_vertices[i];
      if (btFabs(p.x()) > x_max || btFabs(p.y()) > y_max) return false;
      if (p.z() < z_min) {
        z_min = p.z();
        lowest_table = p;
      }
    }
    const btScalar distance = z_min - half.z();  // cores' gap: the box's vertices carry its margin
    if (distance < -edge_guard_m_) return false;
    add_nearest_point(table, hull, lowest_table, distance, result);
    if (distance < 0) {
      const btVector3 up = table->getWorldTransform().getBasis().getColumn(2);
      const btVector3 normal_on_1 = table_first_ ? -up : up;  // GJK's normal: on body 1, towards body 0
      const btScalar threshold = manifold_->getContactBreakingThreshold() + result->m_closestPointDistanceThreshold;
      vertices_1_.resize(0);
      btPolyhedralContactClipping::clipHullAgainstHull(
          normal_on_1, table_first_ ? *table_poly : *hull_poly, table_first_ ? *hull_poly : *table_poly,
          w0->getWorldTransform(), w1->getWorldTransform(), distance - threshold, threshold, vertices_1_,
          vertices_2_, *result);
    }
    return true;
  }

  /// GJK's one point as btConvexConvexAlgorithm reports it: on body 1's core, at the cores'
  /// distance, when the margin-grown shapes come within both margins and the breaking threshold.
  void add_nearest_point(const btCollisionObjectWrapper* table, const btCollisionObjectWrapper* hull,
                         const btVector3& lowest_table, btScalar distance, btManifoldResult* result) {
    const btCollisionShape* hull_shape = hull->getCollisionShape();
    const btScalar hull_margin = hull_shape->getShapeType() == BOX_SHAPE_PROXYTYPE ? 0 : hull_shape->getMargin();
    const btScalar reach = hull_shape->getMargin() + table->getCollisionShape()->getMargin() +
                           manifold_->getContactBreakingThreshold() + result->m_closestPointDistanceThreshold;
    if (distance - hull_margin >= reach) return;
    const btTransform& T_world_table = table->getWorldTransform();
    const btVector3 up = T_world_table.getBasis().getColumn(2);
    if (table_first_) {
      result->addContactPoint(-up, T_world_table * lowest_table, distance);  // body 1 is the hull
    } else {
      const btVector3 on_top(lowest_table.x(), lowest_table.y(), lowest_table.z() - distance);
      result->addContactPoint(up, T_world_table * on_top, distance);
    }
  }

  bool table_first_;
  btCollisionAlgorithmCreateFunc* bullet_create_;
  btScalar edge_guard_m_;
  TableContactCounts& counts_;
  btPersistentManifold* manifold_ = nullptr;
  btCollisionAlgorithm* bullet_ = nullptr;
  btVertexArray vertices_1_, vertices_2_;
};

}  // namespace

struct TableContact::CreateFunc : btCollisionAlgorithmCreateFunc {
  btCollisionAlgorithmCreateFunc* box_hull = nullptr;
  btCollisionAlgorithmCreateFunc* hull_box = nullptr;
  const btCollisionObject* table = nullptr;
  btScalar edge_guard_m = 0;
  TableContactCounts counts;

  btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                 const btCollisionObjectWrapper* w0,
                                                 const btCollisionObjectWrapper* w1) override {
    const bool table_first = w0->getCollisionShape()->getShapeType() == BOX_SHAPE_PROXYTYPE;
    btCollisionAlgorithmCreateFunc* bullet = table_first ? box_hull : hull_box;
    const btCollisionObjectWrapper* t = table_first ? w0 : w1;
    if (!table || t->getCollisionObject() != table) return bullet->CreateCollisionAlgorithm(ci, w0, w1);
    void* memory = ci.m_dispatcher1->allocateCollisionAlgorithm(sizeof(TableAlgorithm));
    return new (memory) TableAlgorithm(ci, w0, w1, table_first, bullet, edge_guard_m, counts);
  }
};

TableContact::TableContact(btCollisionDispatcher& dispatcher, btCollisionAlgorithmCreateFunc* box_hull,
                           btCollisionAlgorithmCreateFunc* hull_box, double edge_guard_m)
    : create_(std::make_unique<CreateFunc>()) {
  create_->box_hull = box_hull;
  create_->hull_box = hull_box;
  create_->edge_guard_m = btScalar(edge_guard_m);
  dispatcher.registerCollisionCreateFunc(BOX_SHAPE_PROXYTYPE, CONVEX_HULL_SHAPE_PROXYTYPE, create_.get());
  dispatcher.registerCollisionCreateFunc(CONVEX_HULL_SHAPE_PROXYTYPE, BOX_SHAPE_PROXYTYPE, create_.get());
}

TableContact::~TableContact() = default;

void TableContact::set_table(const btCollisionObject* table) { create_->table = table; }

const TableContactCounts& TableContact::counts() const { return create_->counts; }

}  // namespace graspbench::bullet_check
