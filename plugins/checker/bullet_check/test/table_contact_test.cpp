// The table's half-space contacts against physics: a resting box keeps its height within the
// margin and its patch carries its weight (normal impulses m g dt a step); a sliding box
// decelerates at mu g; near an edge the finite table is kept (an overhanging box stays, a box
// whose centre of mass is beyond the edge tips off).
#include "table_contact.hpp"

#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <memory>
#include <vector>

namespace graspbench::bullet_check {
namespace {

constexpr double kDt = 1.0 / 240.0;  // the checker's step [s]
constexpr double kGravity = 9.81;
constexpr double kMargin = 0.001;    // the checker's collision margin [m]
constexpr double kHalfSize = 0.025;  // box half edge [m]
constexpr double kMass = 0.2;        // [kg]
const btVector3 kTableHalf(0.6, 0.4, 0.02);  // table top at z = 0

/// A table (box, top at z = 0, friction 0.8) and a 5 cm box as a one-hull compound (as the
/// checker builds objects), both with polyhedral features, in a world whose box-hull pairs with
/// the table go through TableContact.
class TableWorld {
 public:
  explicit TableWorld(const btVector3& box_centre_m, double box_friction = 0.5) {
    dispatcher_ = std::make_unique<btCollisionDispatcher>(&config_);
    contact_ = std::make_unique<TableContact>(
        *dispatcher_, config_.getCollisionAlgorithmCreateFunc(BOX_SHAPE_PROXYTYPE, CONVEX_HULL_SHAPE_PROXYTYPE),
        config_.getCollisionAlgorithmCreateFunc(CONVEX_HULL_SHAPE_PROXYTYPE, BOX_SHAPE_PROXYTYPE), 0.01);
    world_ = std::make_unique<btDiscreteDynamicsWorld>(dispatcher_.get(), &broadphase_, &solver_, &config_);
    world_->setGravity(btVector3(0, 0, btScalar(-kGravity)));
    world_->getSolverInfo().m_numIterations = 30;

    table_shape_ = std::make_unique<btBoxShape>(kTableHalf);
    table_shape_->setMargin(btScalar(kMargin));
    table_shape_->initializePolyhedralFeatures();
    btRigidBody::btRigidBodyConstructionInfo ti(0, nullptr, table_shape_.get());
    ti.m_startWorldTransform.setOrigin(btVector3(0, 0, -kTableHalf.z()));
    ti.m_friction = 0.8;
    table_ = std::make_unique<btRigidBody>(ti);
    world_->addRigidBody(table_.get());
    contact_->set_table(table_.get());

    hull_ = std::make_unique<btConvexHullShape>();
    for (int i = 0; i < 8; ++i) {
      hull_->addPoint(btVector3(i & 1 ? kHalfSize : -kHalfSize, i & 2 ? kHalfSize : -kHalfSize,
                                i & 4 ? kHalfSize : -kHalfSize),
                      false);
    }
    hull_->setMargin(btScalar(kMargin));
    hull_->recalcLocalAabb();
    hull_->initializePolyhedralFeatures();
    compound_ = std::make_unique<btCompoundShape>();
    compound_->addChildShape(btTransform::getIdentity(), hull_.get());
    compound_->setMargin(btScalar(kMargin));
    btVector3 inertia;
    btBoxShape(btVector3(kHalfSize, kHalfSize, kHalfSize)).calculateLocalInertia(btScalar(kMass), inertia);
    btRigidBody::btRigidBodyConstructionInfo bi(btScalar(kMass), nullptr, compound_.get(), inertia);
    bi.m_startWorldTransform.setOrigin(box_centre_m);
    bi.m_friction = btScalar(box_friction);
    box_ = std::make_unique<btRigidBody>(bi);
    box_->setActivationState(DISABLE_DEACTIVATION);
    world_->addRigidBody(box_.get());
  }
  ~TableWorld() {
    world_->removeRigidBody(box_.get());
    world_->removeRigidBody(table_.get());
  }

  void step(int n = 1) {
    for (int i = 0; i < n; ++i) world_->stepSimulation(btScalar(kDt), 0, btScalar(kDt));
  }
  /// Sum of the normal impulses [N s] of the last step's box-table contacts, and their count.
  double normal_impulse(int* points) const {
    double sum = 0;
    *points = 0;
    for (int m = 0; m < dispatcher_->getNumManifolds(); ++m) {
      const btPersistentManifold* mf = dispatcher_->getManifoldByIndexInternal(m);
      for (int k = 0; k < mf->getNumContacts(); ++k) {
        sum += mf->getContactPoint(k).getAppliedImpulse();
        ++*points;
      }
    }
    return sum;
  }
  btRigidBody& box() { return *box_; }
  const TableContactCounts& counts() const { return contact_->counts(); }

 private:
  btDefaultCollisionConfiguration config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<TableContact> contact_;
  btDbvtBroadphase broadphase_;
  btSequentialImpulseConstraintSolver solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> world_;
  std::unique_ptr<btBoxShape> table_shape_;
  std::unique_ptr<btRigidBody> table_;
  std::unique_ptr<btConvexHullShape> hull_;
  std::unique_ptr<btCompoundShape> compound_;
  std::unique_ptr<btRigidBody> box_;
};

TEST(TableContact, RestingBoxKeepsItsHeightAndItsPatchCarriesItsWeight) {
  TableWorld w(btVector3(0.1, -0.05, kHalfSize + 0.002));  // dropped from 2 mm
  w.step(240);
  double impulse = 0;
  int points = 0, min_points = 100;
  for (int i = 0; i < 120; ++i) {
    w.step();
    int n = 0;
    impulse += w.normal_impulse(&n);
    min_points = std::min(min_points, n);
    // Bottom face (the hull's core) within the margin of the top, either side.
    EXPECT_NEAR(w.box().getCenterOfMassPosition().z() - kHalfSize, 0.0, kMargin) << "step " << i;
  }
  points = min_points;
  // Resting: the table carries the weight, m g per second of impulse.
  EXPECT_NEAR(impulse / 120, kMass * kGravity * kDt, 0.02 * kMass * kGravity * kDt);
  // A face resting on a face: a patch (three points or more), not one point.
  EXPECT_GE(points, 3);
  EXPECT_LT(w.box().getAngularVelocity().length(), 1e-2);
  EXPECT_GT(w.counts().half_space, 0);
  EXPECT_EQ(w.counts().bullet, 0);  // 10 cm and more from every edge
}

TEST(TableContact, SlidingBoxDeceleratesAtMuG) {
  TableWorld w(btVector3(-0.2, 0.0, kHalfSize), 0.5);
  w.step(120);
  const double v0 = 0.5;  // [m/s] along +x
  w.box().setLinearVelocity(btVector3(btScalar(v0), 0, 0));
  const int n = 24;       // 0.1 s, before it stops (v0 / (mu g) = 0.127 s)
  w.step(n);
  const double mu = 0.5 * 0.8;  // Bullet combines frictions by their product
  const double expected = v0 - mu * kGravity * n * kDt;
  EXPECT_NEAR(w.box().getLinearVelocity().x(), expected, 0.03 * v0);
  EXPECT_NEAR(w.box().getLinearVelocity().y(), 0.0, 1e-3);
  EXPECT_EQ(w.counts().bullet, 0);
}

TEST(TableContact, BoxOverhangingTheEdgeRestsOnTheFiniteTable) {
  // Centre 12.5 mm inside the +x edge: the box overhangs by half its width and its centre of
  // mass is over the table, so it stays; its vertices are within the guard, so Bullet's path.
  TableWorld w(btVector3(kTableHalf.x() - 0.0125, 0.0, kHalfSize));
  w.step(240);
  EXPECT_NEAR(w.box().getCenterOfMassPosition().z() - kHalfSize, 0.0, kMargin);
  EXPECT_NEAR(w.box().getCenterOfMassPosition().x(), kTableHalf.x() - 0.0125, 1e-3);
  EXPECT_GT(w.counts().bullet, 0);
}

TEST(TableContact, BoxWithItsCentreBeyondTheEdgeTipsOff) {
  // Centre 15 mm beyond the edge: no support under the centre of mass on a finite table (a
  // half-space would hold it). In 0.5 s it has fallen well below the top.
  TableWorld w(btVector3(kTableHalf.x() + 0.015, 0.0, kHalfSize));
  w.step(120);
  EXPECT_LT(w.box().getCenterOfMassPosition().z(), -0.05);
}

}  // namespace
}  // namespace graspbench::bullet_check
