#pragma once
/// \file row_solver.hpp
/// Bullet's multibody constraint solver with its rigid-body rows solved by SSE2 code.
///
/// Debian's Bullet is built without SIMD on Linux (btScalar.h enables SSE only for Windows and
/// Apple), so every rigid-body row of every iteration runs the scalar reference: a rigid-body
/// hand's joint, friction and contact rows are most of a grasp step. The two row solvers here do
/// the same arithmetic in the same order (each product and sum rounded as the scalar reference
/// rounds it; SSE2 has no fused multiply-add), only four lanes at a time for the velocity updates,
/// so the impulses, and so the whole simulation, are the same bit for bit
/// (docs/physics_check.md, "Speed work (session 5): SSE2 rows"). Without SSE2 it is Bullet's solver.

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>

#if defined(__SSE2__) && !defined(BT_USE_DOUBLE_PRECISION)
#define GRASPBENCH_SSE2_ROWS 1
#endif

namespace graspbench::bullet_check {

#ifdef GRASPBENCH_SSE2_ROWS
/// One projected Gauss-Seidel row between two solver bodies, clamped to [lower, upper] limits
/// (Generic) or to lower only (LowerLimit, the contact normal rows); returns the impulse change
/// over the row's effective mass, as Bullet's does (its residual).
btScalar solve_row_generic(btSolverBody& a, btSolverBody& b, const btSolverConstraint& row);
btScalar solve_row_lower_limit(btSolverBody& a, btSolverBody& b, const btSolverConstraint& row);
#endif

/// btMultiBodyConstraintSolver with the rows above. It puts them in place after each step's
/// set-up (Bullet resets its row functions there whenever the solver mode changes), and when an
/// island has rigid-body rows only (no multibody in it: a rigid-body hand) it runs Bullet's
/// sequential iteration over them itself, in Bullet's order, with the rows inlined.
class Sse2ConstraintSolver : public btMultiBodyConstraintSolver {
 public:
  btScalar solveGroupCacheFriendlySetup(btCollisionObject** bodies, int body_count, btPersistentManifold** manifolds,
                                        int manifold_count, btTypedConstraint** constraints, int constraint_count,
                                        const btContactSolverInfo& info, btIDebugDraw* debug_draw) override;

 protected:
  btScalar solveSingleIteration(int iteration, btCollisionObject** bodies, int body_count,
                                btPersistentManifold** manifolds, int manifold_count, btTypedConstraint** constraints,
                                int constraint_count, const btContactSolverInfo& info,
                                btIDebugDraw* debug_draw) override;

 private:
  bool rigid_rows_only(const btContactSolverInfo& info) const;
  btScalar solve_rigid_iteration(int iteration, btTypedConstraint** constraints, int constraint_count,
                                 const btContactSolverInfo& info);
};

}  // namespace graspbench::bullet_check
