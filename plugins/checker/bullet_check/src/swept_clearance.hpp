#pragma once
/// \file swept_clearance.hpp
/// Clearance of a translating box: the volume a convex body sweeps while it translates is the
/// convex hull of its start and end poses, so for a box it is the hull of its 16 corners. The
/// distance from that hull to a shape bounds from below the distance from the moving box to the
/// shape at every point of the path (docs/physics_check.md, "Speed work (session 4)").

#include <btBulletCollisionCommon.h>

#include <functional>
#include <vector>

namespace graspbench::bullet_check {

/// The 16 corners [m, world] of a box with half extents `half_extents_m` (its outer faces, margin
/// included) at T_world_box and at T_world_box moved by `travel_world_m`: the vertices of the
/// volume the box sweeps translating from the one pose to the other.
std::vector<btVector3> swept_box_corners(const btVector3& half_extents_m, const btTransform& T_world_box,
                                         const btVector3& travel_world_m);

/// A shape the sweep may hit, at its world pose. Boxes count as their sharp outer box (margin
/// included), convex hulls, triangles and other convex shapes with their margin around them
/// (what Bullet's GJK sees; face clipping sees less), compounds child by child, triangle meshes
/// triangle by triangle.
struct ClearanceObstacle {
  const btCollisionShape* shape = nullptr;
  btTransform T_world_shape = btTransform::getIdentity();
};

/// The smallest distance [m] between the convex hull of `points_world` and the obstacles, at
/// most `search_m` (search_m: nothing nearer than that). Each distance is a lower bound, the gap
/// between the two supports along the direction GJK finds (exact when GJK's direction is), so it
/// never exceeds the true distance. Shapes whose cores come within GJK's 0.1 mm, or overlap,
/// give 0 or less (EPA's depth: read it only as "touches"). Obstacles whose bounding box is
/// farther than the best distance so far are not tested (their box is nearer than the shape
/// itself), so the minimum is exact. Throws Error for a shape type it cannot measure.
double hull_clearance_m(const std::vector<btVector3>& points_world, const std::vector<ClearanceObstacle>& obstacles,
                        double search_m);

/// How far a sweep can be proved clear, and with how many clearance tests.
struct ClearPrefix {
  double travel_m = 0;  ///< a travel whose whole sweep (0 to travel_m) is proved clear [m]
  int tests = 0;
};

/// The longest travel in [0, max_travel_m] whose sweep the tests prove clear, to within
/// resolution_m. `margin_m(s)`: a lower bound of the sweep's clearance over travel 0..s minus
/// the clearance it needs (clear: >= 0); each call is one test. The true clearance of a
/// translating body's sweep drops by at most ds when its travel grows by ds (the longer sweep
/// lies within ds of the shorter), so a test at s with margin m >= 0 proves travel s + m clear:
/// bisection that jumps by each clear test's margin. travel_m 0: not even the start is clear.
/// The caller knows max_travel_m is not clear (else it skips the whole sweep); it is not tested.
ClearPrefix clear_prefix(const std::function<double(double)>& margin_m, double max_travel_m, double resolution_m);

}  // namespace graspbench::bullet_check
