// Known geometry in, known answer out (docs/baselines.md): primitives ray-cast on a table.
#include <grasp_rectangle/grasp_rectangle.hpp>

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

// The method's angular resolution: pad rows closing within contact_tolerance_m (+ one grid cell)
// of each other all touch, so faces within atan((tolerance + cell) / pad width) of parallel tie.
double resolution_rad(const GripperModel& g) {
  const grasp_rectangle::Config c;
  return std::atan((c.contact_tolerance_m + c.cell_m) / g.width_m);
}

GraspResult run(const ObjectFrame& f, const GripperModel& g, std::uint64_t seed = 1) {
  return synthesize_on(&grasp_rectangle::synthesize, grasp_rectangle::Config{}, f, g, seed);
}

ObjectFrame box_frame(const Eigen::Vector3d& size_m, double yaw_rad, double azimuth_rad = 0.3) {
  return make_object_frame(box_spec(size_m, yaw_rad, azimuth_rad));
}

// A 5 x 12 x 10 cm box: only rectangles across the 5 cm side have both jaws free at <= 8 cm.
TEST(GraspRectangle, ClosesABoxAcrossItsNarrowSide) {
  const GripperModel g = franka();
  const ObjectFrameSpec s = box_spec({0.05, 0.12, 0.10}, 0.4, 0.3);
  const ObjectFrame f = make_object_frame(s);
  const GraspResult r = run(f, g);
  ASSERT_EQ(best_closing_fault(r, s, f, g, Eigen::Vector3d::UnitX(), Closing::along, resolution_rad(g)), "");
  const Grasp& best = r.grasps.front();
  EXPECT_LT(best.approach_axis_world().z(), -0.999);  // straight down
  EXPECT_LE(best.metrics.at("rectangle_opening_m"), 0.07 + 1e-9);  // the narrowest free 1 cm steps past 5 cm
  EXPECT_GT(best.metrics.at("contact_area_min_m2"), 0.0);
  // Pads reach below the top (10 cm) and stop above the table.
  const double tip_z = best.centre_world().z() - (g.finger_depth_m - g.palm_offset_m);
  EXPECT_LT(tip_z, 0.10 - 0.01);
  EXPECT_GT(tip_z, 0.0);
}

TEST(GraspRectangle, ClosesALyingCylinderAcrossItsAxis) {
  const GripperModel g = franka();
  // Seen from high above, as the paper's eye-in-hand camera does: from the default 46 deg the far
  // 28 % of the radius is hidden, and a pad placed past the seen outline would land on it.
  ObjectFrameSpec s = cylinder_spec(0.05, 0.20, true, -0.7);
  s.elevation_rad = 1.3;
  const ObjectFrame f = make_object_frame(s);
  const GraspResult r = run(f, g);
  EXPECT_EQ(best_closing_fault(r, s, f, g, Eigen::Vector3d::UnitX(), Closing::across, resolution_rad(g)), "");
}

TEST(GraspRectangle, ReturnsNothingForAnObjectWiderThanTheOpening) {
  const GripperModel g = franka();  // 8 cm
  const GraspResult r = run(box_frame({0.10, 0.12, 0.08}, 0.2), g);
  EXPECT_EQ(r.status, Status::no_result);
  EXPECT_TRUE(r.grasps.empty());
  EXPECT_NE(r.message.find("exceeds the opening"), std::string::npos) << r.message;
}

TEST(GraspRectangle, RefusesAnUnderActuatedGripper) {
  const GripperModel g = gripper("lacquey_fetch");
  const GraspResult r = run(box_frame({0.05, 0.12, 0.10}, 0.0), g);
  EXPECT_EQ(r.status, Status::invalid_input);
  EXPECT_NE(r.message.find("parallel_jaw"), std::string::npos) << r.message;
}

// Over random boxes, yaws and views: every grasp comes from above, the open hand misses the whole
// true box (seen and unseen faces) and the table, and the box lies between the pads.
TEST(GraspRectangle, PropertyHandClearsTheBoxAndHoldsItOverSeeds) {
  const GripperModel g = franka();
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Rng rng(seed);
    const ObjectFrameSpec spec = random_box_spec(rng);
    const Eigen::Vector3d size = spec.size_m;
    const ObjectFrame f = make_object_frame(spec);
    const GraspResult r = run(f, g, seed);
    // Openings are tried in 1 cm steps: certain when the narrow side leaves 2 cm, impossible when it exceeds the opening.
    if (std::min(size.x(), size.y()) + 0.02 < g.max_opening_m) {
      ASSERT_EQ(r.status, Status::ok) << seed;
    }
    if (std::min(size.x(), size.y()) > g.max_opening_m) {
      ASSERT_EQ(r.status, Status::no_result) << seed;
    }
    const auto surface = sample_surface_camera(spec, f, 0.003);
    for (const Grasp& grasp : r.grasps) {
      EXPECT_LT(grasp.approach_axis_world().z(), -0.999);
      EXPECT_EQ(parallel_grasp_fault(grasp, f, surface, g), "") << "seed " << seed;
    }
  }
}

}  // namespace
