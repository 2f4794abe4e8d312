// Known geometry in, known answer out (docs/baselines.md): primitives ray-cast on a table.
#include <top_down/top_down.hpp>

#include <graspbench/gripper.hpp>
#include <graspbench/synthetic.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace graspbench;
using Shape = ObjectFrameSpec::Shape;

GripperModel franka() { return load_gripper(std::string(GRASPBENCH_SOURCE_DIR) + "/configs/grippers/franka_hand_like.yaml"); }

GraspResult run(const ObjectFrame& f, const GripperModel& g, std::uint64_t seed = 1) {
  return synthesize_on(&top_down::synthesize, top_down::Config{}, f, g, seed);
}

ObjectFrame box_frame(const Eigen::Vector3d& size_m, double yaw_rad, double azimuth_rad = 0.3) {
  return make_object_frame(box_spec(size_m, yaw_rad, azimuth_rad));
}

// A 5 x 12 x 10 cm box: the only horizontal direction a 8 cm jaw can close along is across the 5 cm side.
TEST(TopDown, ClosesABoxAcrossItsNarrowSide) {
  const GripperModel g = franka();
  const double yaw = 0.4;
  const ObjectFrame f = box_frame({0.05, 0.12, 0.10}, yaw);
  const GraspResult r = run(f, g);
  ASSERT_EQ(r.status, Status::ok) << r.message;
  const Grasp& best = r.grasps.front();
  const Eigen::Vector3d narrow_world = f.T_world_object.linear() * Eigen::Vector3d::UnitX();
  EXPECT_GT(std::abs(best.closing_axis_world().dot(narrow_world)), std::cos(3.0 * M_PI / 180.0));
  EXPECT_LT(best.approach_axis_world().dot(Eigen::Vector3d::UnitZ()), -0.999);  // straight down
  EXPECT_NEAR(best.metrics.at("object_width_m"), 0.05, 0.003);
  EXPECT_GE(best.opening_width_m, 0.05);
  EXPECT_LE(best.opening_width_m, g.max_opening_m);
  // Centred across the narrow side: the fingers at +-opening/2 both clear the box faces at +-2.5 cm.
  const Eigen::Vector3d c = best.centre_world() - f.T_world_object.translation();
  EXPECT_LT(std::abs(c.dot(narrow_world)), best.opening_width_m / 2 - 0.025);
  // Pads reach below the top (10 cm) and stop above the table.
  const double tip_z = best.centre_world().z() - (g.finger_depth_m - g.palm_offset_m);
  EXPECT_LT(tip_z, 0.10 - 0.01);
  EXPECT_GT(tip_z, 0.0);
}

TEST(TopDown, ClosesALyingCylinderAcrossItsAxis) {
  const GripperModel g = franka();
  ObjectFrameSpec s;
  s.shape = Shape::cylinder;
  s.size_m = {0.05, 0.0, 0.20};
  s.lying = true;
  s.yaw_rad = -0.7;
  const ObjectFrame f = make_object_frame(s);
  const GraspResult r = run(f, g);
  ASSERT_EQ(r.status, Status::ok) << r.message;
  const Eigen::Vector3d axis_world = f.T_world_object.linear() * Eigen::Vector3d::UnitX();
  EXPECT_LT(std::abs(r.grasps.front().closing_axis_world().dot(axis_world)), std::sin(5.0 * M_PI / 180.0));
}

TEST(TopDown, ReturnsNothingForAnObjectWiderThanTheOpening) {
  const GripperModel g = franka();  // 8 cm
  const GraspResult r = run(box_frame({0.10, 0.12, 0.08}, 0.2), g);
  EXPECT_EQ(r.status, Status::no_result);
  EXPECT_TRUE(r.grasps.empty());
  EXPECT_NE(r.message.find("exceeds the opening"), std::string::npos) << r.message;
}

TEST(TopDown, RefusesAnUnderActuatedGripper) {
  const GripperModel g = load_gripper(std::string(GRASPBENCH_SOURCE_DIR) + "/configs/grippers/lacquey_fetch.yaml");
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
    auto u = [](Rng& r) { return uniform01(r); };
    const Eigen::Vector3d size(0.02 + 0.05 * u(rng), 0.03 + 0.12 * u(rng), 0.03 + 0.15 * u(rng));
    ObjectFrameSpec spec;
    spec.size_m = size;
    spec.yaw_rad = 2 * M_PI * u(rng);
    spec.azimuth_rad = 2 * M_PI * u(rng);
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
