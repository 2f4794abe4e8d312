#include "row_solver.hpp"

#ifdef GRASPBENCH_SSE2_ROWS
#include <emmintrin.h>
#endif

namespace graspbench::bullet_check {

#ifdef GRASPBENCH_SSE2_ROWS
namespace {

// Bullet's Linux build does not align its vectors (ATTRIBUTE_ALIGNED16 is empty there).
__m128 load(const btVector3& v) { return _mm_loadu_ps(v.m_floats); }

/// x·y as btVector3::dot rounds it: (x0 y0 + x1 y1) + x2 y2, in lane 0.
__m128 dot3(__m128 x, __m128 y) {
  const __m128 p = _mm_mul_ps(x, y);
  const __m128 p1 = _mm_shuffle_ps(p, p, _MM_SHUFFLE(1, 1, 1, 1));
  return _mm_add_ss(_mm_add_ss(p, p1), _mm_movehl_ps(p, p));
}

/// The row's velocity change seen by one body: n·Δv + (r × n)·Δω, as Bullet sums it.
float row_velocity(const btVector3& normal, const btVector3& r_cross_n, btSolverBody& body) {
  return _mm_cvtss_f32(_mm_add_ss(dot3(load(normal), load(body.internalGetDeltaLinearVelocity())),
                                  dot3(load(r_cross_n), load(body.internalGetDeltaAngularVelocity()))));
}

/// btSolverBody::internalApplyImpulse: Δv += ((n m⁻¹) λ) f_lin, Δω += a (λ f_ang), lanes x, y, z
/// (w left as it is).
void apply_impulse(btSolverBody& body, const btVector3& normal, const btVector3& angular_component, float impulse) {
  if (!body.m_originalBody) return;
  const __m128 xyz = _mm_castsi128_ps(_mm_set_epi32(0, -1, -1, -1));
  const __m128 lambda = _mm_set1_ps(impulse);
  const __m128 linear = _mm_mul_ps(_mm_mul_ps(_mm_mul_ps(load(normal), load(body.internalGetInvMass())), lambda),
                                   load(body.m_linearFactor));
  const __m128 angular = _mm_mul_ps(load(angular_component), _mm_mul_ps(lambda, load(body.m_angularFactor)));
  btVector3& dv = body.internalGetDeltaLinearVelocity();
  btVector3& dw = body.internalGetDeltaAngularVelocity();
  _mm_storeu_ps(dv.m_floats, _mm_add_ps(load(dv), _mm_and_ps(linear, xyz)));
  _mm_storeu_ps(dw.m_floats, _mm_add_ps(load(dw), _mm_and_ps(angular, xyz)));
}

/// The unclamped impulse change of the row, rounded as Bullet's scalar reference rounds it.
float unclamped_change(btSolverBody& a, btSolverBody& b, const btSolverConstraint& row) {
  float change = row.m_rhs - btScalar(row.m_appliedImpulse) * row.m_cfm;
  const float va = row_velocity(row.m_contactNormal1, row.m_relpos1CrossNormal, a);
  const float vb = row_velocity(row.m_contactNormal2, row.m_relpos2CrossNormal, b);
  change -= va * row.m_jacDiagABInv;
  change -= vb * row.m_jacDiagABInv;
  return change;
}

/// Clamps the row's accumulated impulse to its limits (the upper one only when `kHasUpper`) as
/// Bullet's scalar reference does, and solves it: the velocity changes and Bullet's residual.
template <bool kHasUpper>
btScalar clamp_and_apply(btSolverBody& a, btSolverBody& b, const btSolverConstraint& row) {
  float change = unclamped_change(a, b, row);
  const float sum = btScalar(row.m_appliedImpulse) + change;
  if (sum < row.m_lowerLimit) {
    change = row.m_lowerLimit - row.m_appliedImpulse;
    row.m_appliedImpulse = row.m_lowerLimit;
  } else if (kHasUpper && sum > row.m_upperLimit) {
    change = row.m_upperLimit - row.m_appliedImpulse;
    row.m_appliedImpulse = row.m_upperLimit;
  } else {
    row.m_appliedImpulse = sum;
  }
  apply_impulse(a, row.m_contactNormal1, row.m_angularComponentA, change);
  apply_impulse(b, row.m_contactNormal2, row.m_angularComponentB, change);
  return btScalar(change * (1. / row.m_jacDiagABInv));  // in double, as Bullet's residual is
}

}  // namespace

btScalar solve_row_generic(btSolverBody& a, btSolverBody& b, const btSolverConstraint& row) {
  return clamp_and_apply<true>(a, b, row);
}

btScalar solve_row_lower_limit(btSolverBody& a, btSolverBody& b, const btSolverConstraint& row) {
  return clamp_and_apply<false>(a, b, row);
}

bool Sse2ConstraintSolver::rigid_rows_only(const btContactSolverInfo& info) const {
  return m_multiBodyNonContactConstraints.size() == 0 && m_multiBodyNormalContactConstraints.size() == 0 &&
         m_multiBodyFrictionContactConstraints.size() == 0 && m_multiBodyTorsionalFrictionContactConstraints.size() == 0 &&
         m_multiBodySpinningFrictionContactConstraints.size() == 0 &&
         (info.m_solverMode & (SOLVER_RANDMIZE_ORDER | SOLVER_INTERLEAVE_CONTACT_AND_FRICTION_CONSTRAINTS)) == 0;
}

// btSequentialImpulseConstraintSolver::solveSingleIteration without random order or interleaving:
// joint rows, the typed constraints' own solve, contact normals, friction (limits from the
// normal's impulse), rolling friction (capped at its coefficient); the largest squared residual.
btScalar Sse2ConstraintSolver::solve_rigid_iteration(int iteration, btTypedConstraint** constraints,
                                                     int constraint_count, const btContactSolverInfo& info) {
  btScalar residual = 0;
  auto generic = [&](btSolverConstraint& row) {
    const btScalar r = solve_row_generic(m_tmpSolverBodyPool[row.m_solverBodyIdA], m_tmpSolverBodyPool[row.m_solverBodyIdB], row);
    residual = btMax(residual, r * r);
  };
  for (int j = 0; j < m_tmpSolverNonContactConstraintPool.size(); ++j) {
    btSolverConstraint& row = m_tmpSolverNonContactConstraintPool[m_orderNonContactConstraintPool[j]];
    if (iteration < row.m_overrideNumSolverIterations) generic(row);
  }
  if (iteration >= info.m_numIterations) return btMax(residual, btScalar(0));
  for (int j = 0; j < constraint_count; ++j) {
    if (!constraints[j]->isEnabled()) continue;
    const int a = getOrInitSolverBody(constraints[j]->getRigidBodyA(), info.m_timeStep);
    const int b = getOrInitSolverBody(constraints[j]->getRigidBodyB(), info.m_timeStep);
    constraints[j]->solveConstraintObsolete(m_tmpSolverBodyPool[a], m_tmpSolverBodyPool[b], info.m_timeStep);
  }
  for (int j = 0; j < m_tmpSolverContactConstraintPool.size(); ++j) {
    const btSolverConstraint& row = m_tmpSolverContactConstraintPool[m_orderTmpConstraintPool[j]];
    const btScalar r =
        solve_row_lower_limit(m_tmpSolverBodyPool[row.m_solverBodyIdA], m_tmpSolverBodyPool[row.m_solverBodyIdB], row);
    residual = btMax(residual, r * r);
  }
  for (int j = 0; j < m_tmpSolverContactFrictionConstraintPool.size(); ++j) {
    btSolverConstraint& row = m_tmpSolverContactFrictionConstraintPool[m_orderFrictionConstraintPool[j]];
    const btScalar normal_impulse = m_tmpSolverContactConstraintPool[row.m_frictionIndex].m_appliedImpulse;
    if (!(normal_impulse > btScalar(0))) continue;
    row.m_lowerLimit = -(row.m_friction * normal_impulse);
    row.m_upperLimit = row.m_friction * normal_impulse;
    generic(row);
  }
  for (int j = 0; j < m_tmpSolverContactRollingFrictionConstraintPool.size(); ++j) {
    btSolverConstraint& row = m_tmpSolverContactRollingFrictionConstraintPool[j];
    const btScalar normal_impulse = m_tmpSolverContactConstraintPool[row.m_frictionIndex].m_appliedImpulse;
    if (!(normal_impulse > btScalar(0))) continue;
    btScalar magnitude = row.m_friction * normal_impulse;
    if (magnitude > row.m_friction) magnitude = row.m_friction;
    row.m_lowerLimit = -magnitude;
    row.m_upperLimit = magnitude;
    generic(row);
  }
  // btMultiBodyConstraintSolver folds in its (empty) multibody rows as btMax(residual, 0), which
  // turns a NaN residual into 0: the same here, so even a diverged step stops as it did.
  return btMax(residual, btScalar(0));
}
#endif

btScalar Sse2ConstraintSolver::solveSingleIteration(int iteration, btCollisionObject** bodies, int body_count,
                                                    btPersistentManifold** manifolds, int manifold_count,
                                                    btTypedConstraint** constraints, int constraint_count,
                                                    const btContactSolverInfo& info, btIDebugDraw* debug_draw) {
#ifdef GRASPBENCH_SSE2_ROWS
  if (rigid_rows_only(info)) return solve_rigid_iteration(iteration, constraints, constraint_count, info);
#endif
  return btMultiBodyConstraintSolver::solveSingleIteration(iteration, bodies, body_count, manifolds, manifold_count,
                                                           constraints, constraint_count, info, debug_draw);
}

btScalar Sse2ConstraintSolver::solveGroupCacheFriendlySetup(btCollisionObject** bodies, int body_count,
                                                            btPersistentManifold** manifolds, int manifold_count,
                                                            btTypedConstraint** constraints, int constraint_count,
                                                            const btContactSolverInfo& info, btIDebugDraw* debug_draw) {
  const btScalar result = btMultiBodyConstraintSolver::solveGroupCacheFriendlySetup(
      bodies, body_count, manifolds, manifold_count, constraints, constraint_count, info, debug_draw);
#ifdef GRASPBENCH_SSE2_ROWS
  setConstraintRowSolverGeneric(&solve_row_generic);
  setConstraintRowSolverLowerLimit(&solve_row_lower_limit);
#endif
  return result;
}

}  // namespace graspbench::bullet_check
