// The SSE2 rigid-body rows (row_solver.hpp) against Bullet's scalar reference, row by row: for
// seeded random rows (impulses inside and beyond both limits, one body static) the applied
// impulse, both bodies' velocity changes (all four lanes) and the residual must be the same bits.
#include "row_solver.hpp"

#include <graspbench/rng.hpp>

#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <cstring>

namespace graspbench::bullet_check {
namespace {

#ifdef GRASPBENCH_SSE2_ROWS

btVector3 random_vector(Rng& rng, double scale) {
  return btVector3(btScalar(scale * standard_normal(rng)), btScalar(scale * standard_normal(rng)),
                   btScalar(scale * standard_normal(rng)));
}

btSolverBody random_body(Rng& rng, btRigidBody* original) {
  btSolverBody body;
  std::memset(static_cast<void*>(&body), 0, sizeof(body));
  body.m_deltaLinearVelocity = random_vector(rng, 0.1);
  body.m_deltaAngularVelocity = random_vector(rng, 1.0);
  body.m_linearFactor = btVector3(1, 1, btScalar(uniform_real(rng, 0, 1)));
  body.m_angularFactor = btVector3(1, btScalar(uniform_real(rng, 0, 1)), 1);
  const btScalar inv_mass = btScalar(uniform_real(rng, 0.5, 20));
  body.m_invMass = btVector3(inv_mass, inv_mass, inv_mass);
  body.m_originalBody = original;
  return body;
}

btSolverConstraint random_row(Rng& rng) {
  btSolverConstraint row;
  std::memset(static_cast<void*>(&row), 0, sizeof(row));
  row.m_contactNormal1 = random_vector(rng, 1.0).normalized();
  row.m_contactNormal2 = -row.m_contactNormal1;
  row.m_relpos1CrossNormal = random_vector(rng, 0.05);
  row.m_relpos2CrossNormal = random_vector(rng, 0.05);
  row.m_angularComponentA = random_vector(rng, 5.0);
  row.m_angularComponentB = random_vector(rng, 5.0);
  row.m_jacDiagABInv = btScalar(uniform_real(rng, 0.01, 2));
  row.m_rhs = btScalar(uniform_real(rng, -0.5, 0.5));
  row.m_cfm = btScalar(uniform_real(rng, 0, 0.1));
  row.m_appliedImpulse = btScalar(uniform_real(rng, -0.3, 0.3));
  // Limits that the update often crosses, on either side.
  row.m_lowerLimit = btScalar(uniform_real(rng, -0.3, 0.1));
  row.m_upperLimit = row.m_lowerLimit + btScalar(uniform_real(rng, 0, 0.4));
  return row;
}

bool same_bits(const void* a, const void* b, std::size_t n) { return std::memcmp(a, b, n) == 0; }

void expect_same_rows(btSingleConstraintRowSolver reference, btSingleConstraintRowSolver sse2, const char* kind) {
  btRigidBody original(btRigidBody::btRigidBodyConstructionInfo(1, nullptr, nullptr));
  Rng rng(11);
  int clamped_low = 0, clamped_high = 0;
  for (int i = 0; i < 20000; ++i) {
    btSolverBody a = random_body(rng, &original);
    btSolverBody b = random_body(rng, i % 4 == 0 ? nullptr : &original);  // every fourth: static
    const btSolverConstraint row = random_row(rng);
    btSolverBody a_ref = a, b_ref = b;
    btSolverConstraint row_ref = row;
    const btScalar residual_ref = reference(a_ref, b_ref, row_ref);
    const btScalar residual = sse2(a, b, row);
    ASSERT_TRUE(same_bits(&residual, &residual_ref, sizeof(btScalar))) << kind << " row " << i;
    ASSERT_TRUE(same_bits(&row.m_appliedImpulse, &row_ref.m_appliedImpulse, sizeof(row.m_appliedImpulse)))
        << kind << " row " << i;
    ASSERT_TRUE(same_bits(&a.m_deltaLinearVelocity, &a_ref.m_deltaLinearVelocity, sizeof(btVector3))) << i;
    ASSERT_TRUE(same_bits(&a.m_deltaAngularVelocity, &a_ref.m_deltaAngularVelocity, sizeof(btVector3))) << i;
    ASSERT_TRUE(same_bits(&b.m_deltaLinearVelocity, &b_ref.m_deltaLinearVelocity, sizeof(btVector3))) << i;
    ASSERT_TRUE(same_bits(&b.m_deltaAngularVelocity, &b_ref.m_deltaAngularVelocity, sizeof(btVector3))) << i;
    clamped_low += row_ref.m_appliedImpulse == row.m_lowerLimit;
    clamped_high += row_ref.m_appliedImpulse == row.m_upperLimit;
  }
  EXPECT_GT(clamped_low, 1000) << kind;  // the limits were exercised, not only the free update
  if (sse2 == &solve_row_generic) {
    EXPECT_GT(clamped_high, 1000) << kind;
  }
}

TEST(Sse2Rows, GenericRowIsBulletsScalarRowBitForBit) {
  btSequentialImpulseConstraintSolver bullet;
  expect_same_rows(bullet.getScalarConstraintRowSolverGeneric(), &solve_row_generic, "generic");
}

TEST(Sse2Rows, LowerLimitRowIsBulletsScalarRowBitForBit) {
  btSequentialImpulseConstraintSolver bullet;
  expect_same_rows(bullet.getScalarConstraintRowSolverLowerLimit(), &solve_row_lower_limit, "lower limit");
}

TEST(Sse2Rows, SolverPutsTheRowsInPlaceForEveryStep) {
  // A box resting on a static box, stepped with two solver modes: after each step's set-up the
  // solver's row functions are the SSE2 ones (Bullet resets them when the mode changes).
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  Sse2ConstraintSolver solver;
  btMultiBodyDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);
  btBoxShape ground_shape(btVector3(1, 1, 0.1));
  btRigidBody ground(btRigidBody::btRigidBodyConstructionInfo(0, nullptr, &ground_shape));
  ground.setWorldTransform(btTransform(btQuaternion::getIdentity(), btVector3(0, 0, -0.1)));
  btBoxShape box_shape(btVector3(0.05, 0.05, 0.05));
  btVector3 inertia;
  box_shape.calculateLocalInertia(1, inertia);
  btRigidBody box(btRigidBody::btRigidBodyConstructionInfo(1, nullptr, &box_shape, inertia));
  box.setWorldTransform(btTransform(btQuaternion::getIdentity(), btVector3(0, 0, 0.049)));
  world.addRigidBody(&ground);
  world.addRigidBody(&box);
  for (const int extra : {0, int(SOLVER_USE_2_FRICTION_DIRECTIONS)}) {
    world.getSolverInfo().m_solverMode |= extra;
    world.stepSimulation(btScalar(1.0 / 240), 0, btScalar(1.0 / 240));
    EXPECT_EQ(solver.getActiveConstraintRowSolverGeneric(), &solve_row_generic);
    EXPECT_EQ(solver.getActiveConstraintRowSolverLowerLimit(), &solve_row_lower_limit);
  }
  world.removeRigidBody(&box);
  world.removeRigidBody(&ground);
}

#endif

}  // namespace
}  // namespace graspbench::bullet_check
