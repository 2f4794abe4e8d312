// Known geometry in, known answer out (docs/baselines.md): primitives ray-cast on a table.
#include <top_down/top_down.hpp>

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
  return synthesize_on(&top_down::synthesize, top_down::Config{}, f, g, seed);
}

ObjectFrame box_frame(const Eigen::Vector3d& size_m, double yaw_rad, double azimuth_rad = 0.3) {
  return make_object_frame(box_spec(size_m, yaw_rad, azimuth_rad));
}

// A 5 x 12 x 10 cm box: the only horizontal direction a 8 cm jaw can close along is across the 5 cm side.
TEST(TopDown, ClosesABoxAcrossItsNarrowSide) {
  const GripperModel g = franka();
  const ObjectFrameSpec s = box_spec({0.05, 0.12, 0.10}, 0.4, 0.3);
  const ObjectFrame f = make_object_frame(s);
  const GraspResult r = run(f, g);
  ASSERT_EQ(best_closing_fault(r, s, f, g, Eigen::Vector3d::UnitX(), Closing::along, 3.0 * M_PI / 180.0), "");
  const Grasp& best = r.grasps.front();
  EXPECT_LT(best.approach_axis_world().z(), -0.999);  // straight down
  EXPECT_NEAR(best.metrics.at("object_width_m"), 0.05, 0.003);
  // Pads reach below the top (10 cm) and stop above the table.
  const double tip_z = best.centre_world().z() - (g.finger_depth_m - g.palm_offset_m);
  EXPECT_LT(tip_z, 0.10 - 0.01);
  EXPECT_GT(tip_z, 0.0);
}

TEST(TopDown, ClosesALyingCylinderAcrossItsAxis) {
  const GripperModel g = franka();
  const ObjectFrameSpec s = cylinder_spec(0.05, 0.20, true, -0.7);
  const ObjectFrame f = make_object_frame(s);
  const GraspResult r = run(f, g);
  EXPECT_EQ(best_closing_fault(r, s, f, g, Eigen::Vector3d::UnitX(), Closing::across, 5.0 * M_PI / 180.0), "");
}

TEST(TopDown, ReturnsNothingForAnObjectWiderThanTheOpening) {
  const GripperModel g = franka();  // 8 cm
  const GraspResult r = run(box_frame({0.10, 0.12, 0.08}, 0.2), g);
  EXPECT_EQ(r.status, Status::no_result);
  EXPECT_TRUE(r.grasps.empty());
  EXPECT_NE(r.message.find("exceeds the opening"), std::string::npos) << r.message;
}

TEST(TopDown, RefusesAnUnderActuatedGripper) {
  const GripperModel g = gripper("lacquey_fetch");
  const GraspResult r = run(box_frame({0.05, 0.12, 0.10}, 0.0), g);
  EXPECT_EQ(r.status, Status::invalid_input);
  EXPECT_NE(r.message.find("parallel_jaw"), std::string::npos) << r.message;
}

// Over random boxes, yaws and views: every grasp comes from above, the open hand misses the whole
// true box (seen and unseen faces) and the table, and the box lies between the pads.
TEST(TopDown, PropertyHandClearsTheBoxAndHoldsItOverSeeds) {
  const GripperModel g = franka();
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Rng rng(seed);
    const ObjectFrameSpec spec = random_box_spec(rng);
    const Eigen::Vector3d size = spec.size_m;
    const ObjectFrame f = make_object_frame(spec);
    const GraspResult r = run(f, g, seed);
    const double need_m = std::min(size.x(), size.y()) + 2 * top_down::Config{}.clearance_m;
    if (std::abs(need_m - g.max_opening_m) < 0.004) continue;  // too close to call at a 5 deg step
    const bool fits = need_m <= g.max_opening_m;
    ASSERT_EQ(r.status, fits ? Status::ok : Status::no_result) << "seed " << seed << " " << r.message;
    EXPECT_EQ(first_grasp_fault(r, spec, f, g), "") << "seed " << seed;
    for (const Grasp& grasp : r.grasps) EXPECT_LT(grasp.approach_axis_world().z(), -0.999) << "seed " << seed;
  }
}

}  // namespace
