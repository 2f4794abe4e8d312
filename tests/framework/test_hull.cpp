// convex_hull_triangles (Qhull): known solids in, their faces out.
#include <graspbench/mesh.hpp>
#include <graspbench/rng.hpp>

#include <gtest/gtest.h>

#include <set>

namespace graspbench {
namespace {

/// Every point lies on the inner side of (or on) every triangle's plane.
void expect_encloses(const std::vector<Eigen::Vector3d>& pts, const std::vector<Eigen::Vector3i>& tris) {
  for (const auto& t : tris) {
    const Eigen::Vector3d n = (pts[t[1]] - pts[t[0]]).cross(pts[t[2]] - pts[t[0]]).normalized();
    for (const auto& p : pts) EXPECT_LE(n.dot(p - pts[t[0]]), 1e-6) << t.transpose();
  }
}

TEST(ConvexHull, CubeWithInteriorPointsHasTheCornersAndSixFaces) {
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 8; ++i) pts.emplace_back(i & 1 ? 0.05 : -0.05, i & 2 ? 0.03 : -0.03, i & 4 ? 0.1 : 0.0);
  Rng rng = make_rng(1, 0, "hull");
  for (int i = 0; i < 200; ++i)
    pts.emplace_back(uniform_real(rng, -0.04, 0.04), uniform_real(rng, -0.02, 0.02), uniform_real(rng, 0.01, 0.09));
  const auto tris = convex_hull_triangles(pts);
  std::set<int> used;
  double area = 0.0;
  for (const auto& t : tris) {
    for (int k = 0; k < 3; ++k) used.insert(t[k]);
    area += 0.5 * (pts[t[1]] - pts[t[0]]).cross(pts[t[2]] - pts[t[0]]).norm();
  }
  EXPECT_EQ(used, (std::set<int>{0, 1, 2, 3, 4, 5, 6, 7}));  // only the corners
  EXPECT_NEAR(area, 2 * (0.1 * 0.06 + 0.1 * 0.1 + 0.06 * 0.1), 1e-6);  // the box's surface
  expect_encloses(pts, tris);
}

TEST(ConvexHull, FlatPointsSpanNoVolume) {
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 20; ++i) pts.emplace_back(0.01 * i, 0.02 * (i % 3), 0.0);
  EXPECT_TRUE(convex_hull_triangles(pts).empty());
  EXPECT_TRUE(convex_hull_triangles({}).empty());
}

}  // namespace
}  // namespace graspbench
