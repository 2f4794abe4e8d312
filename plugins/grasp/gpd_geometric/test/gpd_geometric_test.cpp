// Known geometry in, known answer out (docs/baselines.md): primitives ray-cast on a table.
#include <gpd_geometric/gpd_geometric.hpp>

#include <graspbench/gripper.hpp>
#include <graspbench/parallel_jaw.hpp>
#include <graspbench/synthetic.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace graspbench;
using Shape = ObjectFrameSpec::Shape;

GripperModel gripper(const std::string& name) {
  return load_gripper(std::string(GRASPBENCH_SOURCE_DIR) + "/configs/grippers/" + name + ".yaml");
}
GripperModel franka() { return gripper("franka_hand_like"); }

GraspResult run(const ObjectFrame& f, const GripperModel& g, std::uint64_t seed = 1, int samples = 60) {
  gpd_geometric::Config c;
  c.num_samples = samples;
  return synthesize_on(&gpd_geometric::synthesize, c, f, g, seed);
}

// The antipodal test's resolution: the friction cone plus the error of PCA normals on a rendered
// view (a few degrees).
const double kConeRad = (gpd_geometric::Config{}.friction_coeff + 5.0) * M_PI / 180.0;

// A 5 x 12 x 10 cm box: the only pair of opposite faces within an 8 cm opening are the 12 x 10 cm
// faces 5 cm apart. One view shows at most one of them (full antipodal labels need both), so the
// best hand is half antipodal with its closing axis within the cone of the narrow side's normal.
TEST(GpdGeometric, ClosesABoxAcrossItsNarrowSide) {
  const GripperModel g = franka();
  const ObjectFrameSpec s = box_spec({0.05, 0.12, 0.10}, 0.4, 0.3);
  const ObjectFrame f = make_object_frame(s);
  const GraspResult r = run(f, g);
  EXPECT_EQ(best_closing_fault(r, s, f, g, Eigen::Vector3d::UnitX(), Closing::along, kConeRad), "");
  ASSERT_FALSE(r.grasps.empty());
  EXPECT_GE(r.grasps.front().metrics.at("antipodal_label"), 1.0);
}

// An upright 6 cm cylinder: surface normals are radial, so an antipodal hand closes across the axis.
TEST(GpdGeometric, ClosesAnUprightCylinderAcrossItsAxis) {
  const GripperModel g = franka();
  ObjectFrameSpec s = cylinder_spec(0.06, 0.18, false);
  s.elevation_rad = 0.5;
  const ObjectFrame f = make_object_frame(s);
  const GraspResult r = run(f, g);
  EXPECT_EQ(best_closing_fault(r, s, f, g, Eigen::Vector3d::UnitZ(), Closing::across, kConeRad), "");
}

// A 12 cm cube offers no pair of opposite faces within 8 cm: no hand is fully antipodal, and with
// min_antipodal_label = 2 nothing is returned. (At the default 1, GPD's candidate stage keeps
// half-antipodal pinches of an edge: the learned classifier is what rejects those; docs/baselines.md.)
TEST(GpdGeometric, ReturnsNoFullyAntipodalHandForAnObjectWiderThanTheOpening) {
  const GripperModel g = franka();
  const ObjectFrame f = make_object_frame(box_spec({0.12, 0.12, 0.12}, 0.3));
  const GraspResult r = run(f, g);
  for (const Grasp& grasp : r.grasps) EXPECT_LT(grasp.metrics.at("antipodal_label"), 2.0);
  gpd_geometric::Config full;
  full.num_samples = 60;
  full.min_antipodal_label = 2;
  const GraspResult strict = synthesize_on(&gpd_geometric::synthesize, full, f, g, 1);
  EXPECT_EQ(strict.status, Status::no_result) << strict.message;
  EXPECT_TRUE(strict.grasps.empty());
}

TEST(GpdGeometric, RefusesAnUnderActuatedGripper) {
  const GripperModel g = gripper("lacquey_fetch");
  const GraspResult r = run(make_object_frame(ObjectFrameSpec{}), g);
  EXPECT_EQ(r.status, Status::invalid_input);
  EXPECT_NE(r.message.find("parallel_jaw"), std::string::npos) << r.message;
}

// Over random boxes and cylinders and views: GPD checks hands against the points it sees, so no
// returned hand holds a seen point or reaches below the table, every one has seen points between
// its fingers, and the same seed gives the same hands.
TEST(GpdGeometric, PropertyHandsClearTheSeenCloudAndHoldItOverSeeds) {
  const GripperModel g = franka();
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    Rng rng(seed);
    auto u = [](Rng& r) { return uniform01(r); };
    ObjectFrameSpec s;
    s.shape = seed % 2 ? Shape::box : Shape::cylinder;
    s.size_m = Eigen::Vector3d(0.03 + 0.04 * u(rng), 0.05 + 0.1 * u(rng), 0.06 + 0.12 * u(rng));
    s.yaw_rad = 2 * M_PI * u(rng);
    s.azimuth_rad = 2 * M_PI * u(rng);
    s.elevation_rad = 0.4 + 0.8 * u(rng);
    const ObjectFrame f = make_object_frame(s);
    const GraspResult r = run(f, g, seed, 30);
    ASSERT_NE(r.status, Status::invalid_input) << "seed " << seed << " " << r.message;
    std::vector<Eigen::Vector3d> seen;
    for (const Eigen::Vector3f& p : f.object_cloud_camera.points) seen.push_back(p.cast<double>());
    for (const Grasp& grasp : r.grasps) {
      const Eigen::Isometry3d T_camera_grasp = f.frame.T_world_camera.inverse() * grasp.T_world_grasp;
      EXPECT_EQ(points_in_hand(seen, T_camera_grasp, grasp.opening_width_m, g, -0.001), 0) << "seed " << seed;
      EXPECT_GT(grasp.metrics.at("closing_points"), 0.0) << "seed " << seed;
      EXPECT_GE(grasp.metrics.at("antipodal_label"), 1.0) << "seed " << seed;
    }
    const GraspResult again = run(f, g, seed, 30);
    ASSERT_EQ(again.grasps.size(), r.grasps.size());
    for (std::size_t i = 0; i < r.grasps.size(); ++i)
      EXPECT_TRUE(again.grasps[i].T_world_grasp.isApprox(r.grasps[i].T_world_grasp, 0.0));
  }
}

}  // namespace
