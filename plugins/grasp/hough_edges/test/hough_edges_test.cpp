// Known geometry in, known answer out (docs/baselines.md): primitives ray-cast on a table.
#include <hough_edges/hough_edges.hpp>

#include <graspbench/gripper.hpp>
#include <graspbench/synthetic.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace graspbench;

GripperModel gripper(const std::string& name) {
  return load_gripper(std::string(GRASPBENCH_SOURCE_DIR) + "/configs/grippers/" + name + ".yaml");
}
GripperModel franka() { return gripper("franka_hand_like"); }

GraspResult run(const ObjectFrame& f, const GripperModel& g, std::uint64_t seed = 1) {
  return synthesize_on(&hough_edges::synthesize, hough_edges::Config{}, f, g, seed);
}

ObjectFrame box_frame(const Eigen::Vector3d& size_m, double yaw_rad, double azimuth_rad = 0.3) {
  return make_object_frame(box_spec(size_m, yaw_rad, azimuth_rad));
}

// A 5 x 12 x 10 cm box: its outline's parallel edges are 5 cm and 12 cm apart; only the first pair fits.
TEST(HoughEdges, ClosesABoxAcrossItsNarrowSide) {
  const GripperModel g = franka();
  const ObjectFrameSpec s = box_spec({0.05, 0.12, 0.10}, 0.4, 0.3);
  const ObjectFrame f = make_object_frame(s);
  const GraspResult r = run(f, g);
  ASSERT_EQ(best_closing_fault(r, s, f, g, Eigen::Vector3d::UnitX(), Closing::along, 5.0 * M_PI / 180.0), "");
  const Grasp& best = r.grasps.front();
  EXPECT_LT(best.approach_axis_world().z(), -0.999);  // straight down
  EXPECT_NEAR(best.metrics.at("edge_distance_m"), 0.05, 0.004);
  // Pads reach below the top (10 cm) and stop above the table.
  const double tip_z = best.centre_world().z() - (g.finger_depth_m - g.palm_offset_m);
  EXPECT_LT(tip_z, 0.10 - 0.01);
  EXPECT_GT(tip_z, 0.0);
}

TEST(HoughEdges, ClosesALyingCylinderAcrossItsAxis) {
  const GripperModel g = franka();
  ObjectFrameSpec s = cylinder_spec(0.05, 0.20, true, -0.7);
  s.elevation_rad = 1.3;  // from high above: the two outline generators are a diameter apart on the table
  const ObjectFrame f = make_object_frame(s);
  const GraspResult r = run(f, g);
  EXPECT_EQ(best_closing_fault(r, s, f, g, Eigen::Vector3d::UnitX(), Closing::across, 5.0 * M_PI / 180.0), "");
}

TEST(HoughEdges, ReturnsNothingForAnObjectWiderThanTheOpening) {
  const GripperModel g = franka();  // 8 cm
  const GraspResult r = run(box_frame({0.10, 0.12, 0.08}, 0.2), g);
  EXPECT_EQ(r.status, Status::no_result);
  EXPECT_TRUE(r.grasps.empty());
  EXPECT_NE(r.message.find("exceeds the opening"), std::string::npos) << r.message;
}

TEST(HoughEdges, RefusesAnUnderActuatedGripper) {
  const GripperModel g = gripper("lacquey_fetch");
  const GraspResult r = run(box_frame({0.05, 0.12, 0.10}, 0.0), g);
  EXPECT_EQ(r.status, Status::invalid_input);
  EXPECT_NE(r.message.find("parallel_jaw"), std::string::npos) << r.message;
}

// Over random boxes, yaws and views: every grasp comes from above, the open hand misses the whole
// true box (seen and unseen faces) and the table, and the box lies between the pads.
TEST(HoughEdges, PropertyHandClearsTheBoxAndHoldsItOverSeeds) {
  const GripperModel g = franka();
  int found = 0, fits = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Rng rng(seed);
    const ObjectFrameSpec spec = random_box_spec(rng);
    const Eigen::Vector3d size = spec.size_m;
    const ObjectFrame f = make_object_frame(spec);
    const GraspResult r = run(f, g, seed);
    if (std::min(size.x(), size.y()) + 2 * hough_edges::Config{}.clearance_m > g.max_opening_m + 0.002) {
      EXPECT_EQ(r.status, Status::no_result) << seed;
    }
    found += r.grasps.empty() ? 0 : 1;
    fits += std::min(size.x(), size.y()) + 0.03 < g.max_opening_m ? 1 : 0;
    const auto surface = sample_surface_camera(spec, f, 0.003);
    for (const Grasp& grasp : r.grasps) {
      EXPECT_LT(grasp.approach_axis_world().z(), -0.999);
      EXPECT_EQ(parallel_grasp_fault(grasp, f, surface, g), "") << "seed " << seed;
    }
  }
  EXPECT_GE(found, fits / 2);  // the outline shows a parallel pair in most views of a box that fits
}

}  // namespace
