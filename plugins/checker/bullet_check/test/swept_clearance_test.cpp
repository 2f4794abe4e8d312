// Clearance of a translating box, against distances worked out by hand.
#include "swept_clearance.hpp"

#include <graspbench/rng.hpp>

#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <memory>

namespace graspbench::bullet_check {
namespace {

// A 2 cm cube centred at the origin, moving 10 cm up (+z): it sweeps x, y in [-1, 1] cm,
// z in [-1, 11] cm.
const btVector3 kHalf(0.01f, 0.01f, 0.01f);
const btVector3 kTravel(0, 0, 0.1f);

btTransform at(double x, double y, double z) { return btTransform(btQuaternion::getIdentity(), btVector3(x, y, z)); }

double sweep_clearance(const btCollisionShape& shape, const btTransform& T, const btVector3& travel = kTravel,
                       double search_m = 0.1) {
  return hull_clearance_m(swept_box_corners(kHalf, btTransform::getIdentity(), travel), {{&shape, T}}, search_m);
}

constexpr double kTol = 1e-5;  // GJK in single precision, coordinates of 0.1 m

TEST(SweptClearance, CornersAreTheBoxAtBothEnds) {
  const btTransform T(btQuaternion(btVector3(0, 0, 1), btScalar(M_PI / 2)), btVector3(1, 2, 3));
  const auto c = swept_box_corners(btVector3(0.1f, 0.2f, 0.3f), T, btVector3(0, 0, 1));
  ASSERT_EQ(c.size(), 16u);
  for (int k = 0; k < 8; ++k) {
    // Rotated a quarter turn about z: x half extent 0.1 lies along world y, y's 0.2 along x.
    EXPECT_NEAR(std::abs(c[k].x() - 1), 0.2, 1e-6);
    EXPECT_NEAR(std::abs(c[k].y() - 2), 0.1, 1e-6);
    EXPECT_NEAR(std::abs(c[k].z() - 3), 0.3, 1e-6);
    EXPECT_NEAR((c[k + 8] - c[k]).distance(btVector3(0, 0, 1)), 0.0, 1e-6);
  }
}

TEST(SweptClearance, ObstacleBesideThePathAtAKnownGap) {
  // A block whose face is 4 mm beyond the cube's +x face, beside the middle of the path
  // (z in [4, 6] cm): 4 mm from the swept volume.
  btBoxShape block(btVector3(0.01f, 0.05f, 0.01f));
  block.setMargin(0.001f);  // inside the half extents: the outer face stays at x = 1.4 cm
  EXPECT_NEAR(sweep_clearance(block, at(0.024, 0, 0.05)), 0.004, kTol);
  // Edge beside edge: 3 mm along x and 4 mm along y from the swept volume's vertical edge.
  btBoxShape post(btVector3(0.01f, 0.01f, 0.01f));
  EXPECT_NEAR(sweep_clearance(post, at(0.023, 0.024, 0.05)), 0.005, kTol);
}

TEST(SweptClearance, RotatedBoxReachesFartherByItsDiagonal) {
  // The cube turned 45 degrees about z reaches 10 mm x sqrt(2) = 14.14 mm along x: 20 - 14.14 mm
  // from a block whose face is at x = 2 cm.
  btBoxShape block(btVector3(0.01f, 0.05f, 0.01f));
  const btTransform turned(btQuaternion(btVector3(0, 0, 1), btScalar(M_PI / 4)), btVector3(0, 0, 0));
  const double d = hull_clearance_m(swept_box_corners(kHalf, turned, kTravel), {{&block, at(0.03, 0, 0.05)}}, 0.1);
  EXPECT_NEAR(d, 0.02 - 0.01 * std::sqrt(2.0), kTol);
}

TEST(SweptClearance, AxisAlignedBlocksAtRandomMatchTheBoxGap) {
  // The cube's sweep along z is itself the box [-1, 1] x [-1, 1] x [-1, 11] cm, so its distance
  // to an axis-aligned block is the Euclidean gap between the two boxes.
  Rng rng = make_rng(3, 0, "swept-clearance-test");
  for (int i = 0; i < 300; ++i) {
    const btVector3 h(uniform_real(rng, 0.002, 0.03), uniform_real(rng, 0.002, 0.03), uniform_real(rng, 0.001, 0.03));
    const btVector3 c(uniform_real(rng, -0.08, 0.08), uniform_real(rng, -0.08, 0.08), uniform_real(rng, -0.08, 0.18));
    double gap2 = 0;
    const double lo[3] = {-0.01, -0.01, -0.01}, hi[3] = {0.01, 0.01, 0.11};
    for (int k = 0; k < 3; ++k) {
      const double g = std::max({0.0, (c[k] - h[k]) - hi[k], lo[k] - (c[k] + h[k])});
      gap2 += g * g;
    }
    const double gap = std::sqrt(gap2);
    btBoxShape block(h);
    const double d = sweep_clearance(block, at(c.x(), c.y(), c.z()));
    // Never more than the gap; the gap itself beyond GJK's 0.1 mm (cores nearer count as touching).
    EXPECT_LE(d, std::max(gap, 0.0) + kTol) << "block " << i << " at " << c.x() << " " << c.y() << " " << c.z();
    if (gap > 1e-4) {
      EXPECT_NEAR(d, gap, kTol) << "block " << i << " at " << c.x() << " " << c.y() << " " << c.z();
    }
  }
}

TEST(SweptClearance, PathBlockedInTheMiddleThoughBothEndsAreClear) {
  // A 2 mm plate across the path at z = 5 cm: 3.9 cm from the cube at the start (cube top at
  // 1 cm, plate bottom at 4.9 cm) and at the end (cube bottom at 9 cm, plate top at 5.1 cm).
  // Overlapping volumes measure <= 0 (EPA's depth, or 0 when it gives none).
  btBoxShape plate(btVector3(0.05f, 0.05f, 0.001f));
  const btTransform T = at(0, 0, 0.05);
  const btVector3 none(0, 0, 0);
  const double start = hull_clearance_m(swept_box_corners(kHalf, btTransform::getIdentity(), none), {{&plate, T}}, 0.1);
  const double end = hull_clearance_m(swept_box_corners(kHalf, at(0, 0, 0.1), none), {{&plate, T}}, 0.1);
  EXPECT_NEAR(start, 0.039, kTol);
  EXPECT_NEAR(end, 0.039, kTol);
  EXPECT_LE(sweep_clearance(plate, T), 0.0);
}

TEST(SweptClearance, PathJustShortOfAnObstacleAhead) {
  // A plate 3 mm beyond the end of the travel: the cube's top ends at 11 cm, the plate starts
  // at 11.3 cm.
  btBoxShape plate(btVector3(0.05f, 0.05f, 0.001f));
  EXPECT_NEAR(sweep_clearance(plate, at(0, 0, 0.114)), 0.003, kTol);
}

TEST(SweptClearance, HullsCountTheirMarginAndCompoundsTheirChildTransforms) {
  // A 2 cm cube as a hull with a 1 mm margin, its faces 5 mm beyond the swept +x face: 4 mm.
  btConvexHullShape hull;
  for (int k = 0; k < 8; ++k) hull.addPoint(btVector3(k & 1 ? 0.01f : -0.01f, k & 2 ? 0.01f : -0.01f, k & 4 ? 0.01f : -0.01f), false);
  hull.setMargin(0.001f);
  hull.recalcLocalAabb();
  EXPECT_NEAR(sweep_clearance(hull, at(0.025, 0, 0.05)), 0.004, kTol);
  // The same hull as the child of a compound, 5 mm further out along the child transform.
  btCompoundShape compound;
  compound.addChildShape(at(0.005, 0, 0), &hull);
  EXPECT_NEAR(sweep_clearance(compound, at(0.025, 0, 0.05)), 0.009, kTol);
}

TEST(SweptClearance, TriangleMeshesCountEachTriangleWithTheMeshMargin) {
  // A horizontal square of two triangles 6 mm below the start of the path (z = -1.6 cm), 1 mm
  // margin: 5 mm. Moving down instead, the cube passes through it.
  btTriangleMesh tris;
  tris.addTriangle(btVector3(-0.1f, -0.1f, 0), btVector3(0.1f, -0.1f, 0), btVector3(0.1f, 0.1f, 0));
  tris.addTriangle(btVector3(-0.1f, -0.1f, 0), btVector3(0.1f, 0.1f, 0), btVector3(-0.1f, 0.1f, 0));
  btBvhTriangleMeshShape floor(&tris, true);
  floor.setMargin(0.001f);
  EXPECT_NEAR(sweep_clearance(floor, at(0, 0, -0.016)), 0.005, kTol);
  EXPECT_LE(sweep_clearance(floor, at(0, 0, -0.016), btVector3(0, 0, -0.1f)), 0.0);
}

TEST(SweptClearance, NothingWithinTheSearchDistanceGivesTheSearchDistance) {
  btBoxShape far_block(btVector3(0.01f, 0.01f, 0.01f));
  EXPECT_NEAR(sweep_clearance(far_block, at(1.0, 0, 0), kTravel, 0.05), 0.05, 1e-8);
  // The nearest of several shapes.
  btBoxShape near_block(btVector3(0.01f, 0.01f, 0.01f));
  const double d = hull_clearance_m(swept_box_corners(kHalf, btTransform::getIdentity(), kTravel),
                                    {{&far_block, at(0.1, 0, 0)}, {&near_block, at(-0.027, 0, 0.08)}}, 0.1);
  EXPECT_NEAR(d, 0.007, kTol);
}


// ---- The clear prefix of a sweep: the longest travel whose swept volume keeps the clearance.

ClearPrefix cube_prefix(const btCollisionShape& shape, const btTransform& T, double required_m, double resolution_m) {
  return clear_prefix(
      [&](double travel_m) {
        return sweep_clearance(shape, T, btVector3(0, 0, btScalar(travel_m))) - required_m;
      },
      0.1, resolution_m);
}

TEST(SweptClearancePrefix, BlockAheadBesideThePathIsReachedAfterAKnownTravel) {
  // A block whose -x face is 2 mm beside the cube's path (x = 1.2 cm) and whose bottom is at
  // z = 6 cm: the cube's top (1 cm + s) comes within 3 mm of the block's lower edge when
  // (5 cm - s)^2 + (2 mm)^2 = (3 mm)^2, at s* = 5 cm - sqrt(5) mm.
  btBoxShape block(btVector3(0.01f, 0.05f, 0.01f));
  const btTransform T = at(0.022, 0, 0.07);
  const double s_star = 0.05 - std::sqrt(5.0) * 1e-3;
  const ClearPrefix p = cube_prefix(block, T, 0.003, 1e-5);
  EXPECT_LE(p.travel_m, s_star + kTol);
  EXPECT_GE(p.travel_m, s_star - 1e-5 - kTol);
  EXPECT_LE(p.tests, 16);  // bisection of 10 cm to 10 um, less what the margins jump
  // What it proves clear is clear, and a little more travel is not.
  EXPECT_GE(sweep_clearance(block, T, btVector3(0, 0, btScalar(p.travel_m))), 0.003 - kTol);
  EXPECT_LT(sweep_clearance(block, T, btVector3(0, 0, btScalar(s_star + 1e-4))), 0.003);
}

TEST(SweptClearancePrefix, PlateStraightAheadIsProvedByTheFirstMargin) {
  // A plate 4 cm above the cube's top: travel 4 cm - 3 mm keeps 3 mm, exactly what the first
  // test's margin (clearance 4 cm less 3 mm) proves; the bisection only confirms it.
  btBoxShape plate(btVector3(0.05f, 0.05f, 0.001f));
  const ClearPrefix p = cube_prefix(plate, at(0, 0, 0.051), 0.003, 1e-4);
  EXPECT_NEAR(p.travel_m, 0.037, 1e-4 + kTol);
  EXPECT_LE(p.travel_m, 0.037 + kTol);
}

TEST(SweptClearancePrefix, ObstacleWithinTheClearanceAtTheStartGivesNoPrefix) {
  // 2 mm beside the cube where it starts: not even the start keeps 3 mm.
  btBoxShape block(btVector3(0.01f, 0.05f, 0.05f));
  const ClearPrefix p = cube_prefix(block, at(0.022, 0, 0), 0.003, 1e-5);
  EXPECT_EQ(p.travel_m, 0.0);
  EXPECT_EQ(p.tests, 1);
}

}  // namespace
}  // namespace graspbench::bullet_check
