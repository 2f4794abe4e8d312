// Known geometry in, known answer out (docs/baselines.md): primitives ray-cast on a table.
#include <pca_lei2017/pca_lei2017.hpp>

#include <graspbench/gripper.hpp>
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

GraspResult run(const ObjectFrame& f, const GripperModel& g, std::uint64_t seed = 1) {
  return synthesize_on(&pca_lei2017::synthesize, pca_lei2017::Config{}, f, g, seed);
}

ObjectFrameSpec box(const Eigen::Vector3d& size_m, double yaw_rad) {
  ObjectFrameSpec s;
  s.shape = Shape::box;
  s.size_m = size_m;
  s.yaw_rad = yaw_rad;
  s.azimuth_rad = 0.3;
  s.elevation_rad = 1.1;
  return s;
}

// A flat 4 x 15 x 3 cm box seen from above: the first axis is the 15 cm edge, so the hand
// approaches and closes in the box's 4 x 3 cm cross-section. The partial view (the top and one
// side) tilts the second and third axes in that section by some angle t, so the closing axis is
// across the long edge but only near the 4 cm edge, and the width measured is 4 cos t + 3 sin t.
TEST(PcaLei2017, ClosesAFlatBoxAcrossItsLongEdgeFromAbove) {
  const GripperModel g = franka();
  const ObjectFrameSpec spec = box({0.04, 0.15, 0.03}, 0.5);
  const ObjectFrame f = make_object_frame(spec);
  const GraspResult r = run(f, g);
  ASSERT_EQ(best_closing_fault(r, spec, f, g, Eigen::Vector3d::UnitY(), Closing::across, 5.0 * M_PI / 180.0), "");
  const Grasp& best = r.grasps.front();
  const Eigen::Vector3d long_edge = f.T_world_object.linear() * Eigen::Vector3d::UnitY();
  EXPECT_LT(std::abs(best.approach_axis_world().dot(long_edge)), std::sin(5.0 * M_PI / 180.0));
  const double t = std::acos(-best.approach_axis_world().z());  // tilt from the table normal
  EXPECT_LT(t, 30.0 * M_PI / 180.0);
  EXPECT_NEAR(best.metrics.at("object_width_m"), 0.04 * std::cos(t) + 0.03 * std::sin(t), 0.004);
}

TEST(PcaLei2017, ClosesALyingCylinderAcrossItsAxis) {
  const GripperModel g = franka();
  const ObjectFrameSpec s = cylinder_spec(0.05, 0.20, true, 1.0);
  const ObjectFrame f = make_object_frame(s);
  const GraspResult r = run(f, g);
  ASSERT_EQ(r.status, Status::ok) << r.message;
  const Eigen::Vector3d axis = f.T_world_object.linear() * Eigen::Vector3d::UnitX();
  EXPECT_LT(std::abs(r.grasps.front().closing_axis_world().dot(axis)), std::sin(5.0 * M_PI / 180.0));
  EXPECT_EQ(parallel_grasp_fault(r.grasps.front(), f, sample_surface_camera(s, f, 0.003), g), "");
}

TEST(PcaLei2017, ReturnsNothingForAnObjectWiderThanTheOpening) {
  const GripperModel g = franka();
  const GraspResult r = run(make_object_frame(box({0.10, 0.12, 0.02}, 0.2)), g);
  EXPECT_EQ(r.status, Status::no_result);
  EXPECT_TRUE(r.grasps.empty());
}

TEST(PcaLei2017, RefusesAThreeFingerGripper) {
  const GripperModel g = gripper("robotiq_3f");
  const GraspResult r = run(make_object_frame(box({0.04, 0.15, 0.02}, 0.0)), g);
  EXPECT_EQ(r.status, Status::invalid_input);
  EXPECT_FALSE(r.message.empty());
}

// Over random flat and tall boxes and views: no returned grasp puts the open hand through the true
// box or the table, every one has the box between its pads, none approaches from below.
TEST(PcaLei2017, PropertyHandClearsTheBoxAndHoldsItOverSeeds) {
  const GripperModel g = franka();
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Rng rng(seed);
    auto u = [](Rng& r) { return uniform01(r); };
    ObjectFrameSpec spec = box(Eigen::Vector3d(0.02 + 0.04 * u(rng), 0.06 + 0.1 * u(rng), 0.015 + 0.15 * u(rng)),
                               2 * M_PI * u(rng));
    spec.azimuth_rad = 2 * M_PI * u(rng);
    spec.elevation_rad = 0.5 + 0.9 * u(rng);
    const ObjectFrame f = make_object_frame(spec);
    const GraspResult r = run(f, g, seed);
    ASSERT_NE(r.status, Status::invalid_input) << r.message;
    EXPECT_EQ(first_grasp_fault(r, spec, f, g), "") << "seed " << seed;
    for (const Grasp& grasp : r.grasps) EXPECT_LE(grasp.approach_axis_world().z(), 1e-9) << "seed " << seed;
  }
}

}  // namespace
