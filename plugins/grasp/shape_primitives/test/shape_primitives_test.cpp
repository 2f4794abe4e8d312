// Known geometry in, known answer out (docs/baselines.md): primitives ray-cast on a table.
#include <shape_primitives/shape_primitives.hpp>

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
  return synthesize_on(&shape_primitives::synthesize, shape_primitives::Config{}, f, g, seed);
}

double primitive(const Grasp& g) { return g.metrics.at("primitive"); }

TEST(ShapePrimitives, FitsABoxAndClosesItAcrossItsNarrowSide) {
  const GripperModel g = franka();
  ObjectFrameSpec s;
  s.size_m = {0.05, 0.12, 0.10};
  s.yaw_rad = 0.4;
  s.azimuth_rad = 0.3;
  const ObjectFrame f = make_object_frame(s);
  const GraspResult r = run(f, g);
  ASSERT_EQ(r.status, Status::ok) << r.message;
  const Grasp& best = r.grasps.front();
  EXPECT_EQ(primitive(best), double(int(shape_primitives::Primitive::box)));
  const Eigen::Vector3d narrow = f.T_world_object.linear() * Eigen::Vector3d::UnitX();
  EXPECT_GT(std::abs(best.closing_axis_world().dot(narrow)), std::cos(5.0 * M_PI / 180.0));
  EXPECT_LT(best.approach_axis_world().z(), -0.999);  // the box's pre-grasp comes from above
  EXPECT_EQ(parallel_grasp_fault(best, f, sample_surface_camera(s, f, 0.003), g), "");
}

// A 5 cm upright cylinder (6 cm would need exactly the 8 cm opening with 1 cm clearance each side:
// a fit a fraction of a millimetre wide rejects it): the cylinder wins, closed across its axis from the side.
TEST(ShapePrimitives, FitsAnUprightCylinderAndClosesAcrossItsAxisFromTheSide) {
  const GripperModel g = franka();
  ObjectFrameSpec s = cylinder_spec(0.05, 0.18, false);
  s.elevation_rad = 0.5;
  const ObjectFrame f = make_object_frame(s);
  const GraspResult r = run(f, g);
  ASSERT_EQ(r.status, Status::ok) << r.message;
  const Grasp& best = r.grasps.front();
  EXPECT_EQ(primitive(best), double(int(shape_primitives::Primitive::cylinder)));
  EXPECT_NEAR(best.metrics.at("radius_m"), 0.025, 0.004);
  EXPECT_LT(std::abs(best.closing_axis_world().z()), 0.1);   // across the vertical axis
  EXPECT_LT(std::abs(best.approach_axis_world().z()), 0.1);  // a side grasp
  EXPECT_EQ(parallel_grasp_fault(best, f, sample_surface_camera(s, f, 0.003), g), "");
}

TEST(ShapePrimitives, ReturnsNothingForAnObjectWiderThanTheOpening) {
  const GripperModel g = franka();
  ObjectFrameSpec s;
  s.size_m = {0.10, 0.12, 0.08};
  EXPECT_EQ(run(make_object_frame(s), g).status, Status::no_result);
  s.shape = Shape::cylinder;
  s.size_m = {0.10, 0.0, 0.15};
  const GraspResult r = run(make_object_frame(s), g);
  EXPECT_EQ(r.status, Status::no_result);
  EXPECT_TRUE(r.grasps.empty());
}

TEST(ShapePrimitives, RefusesAnUnderActuatedGripper) {
  const GripperModel g = gripper("robotiq_2f85");
  ObjectFrameSpec s;
  EXPECT_EQ(run(make_object_frame(s), g).status, Status::invalid_input);
}

// Over random boxes and cylinders and views: no grasp puts the hand through the true object or the
// table, and every one has the object between its pads.
TEST(ShapePrimitives, PropertyHandClearsTheObjectAndHoldsItOverSeeds) {
  const GripperModel g = franka();
  int found = 0;
  for (std::uint64_t seed = 1; seed <= 16; ++seed) {
    Rng rng(seed);
    auto u = [](Rng& r) { return uniform01(r); };
    ObjectFrameSpec s;
    s.shape = seed % 2 ? Shape::box : Shape::cylinder;
    s.size_m = Eigen::Vector3d(0.03 + 0.04 * u(rng), 0.05 + 0.1 * u(rng), 0.06 + 0.12 * u(rng));
    s.yaw_rad = 2 * M_PI * u(rng);
    s.azimuth_rad = 2 * M_PI * u(rng);
    s.elevation_rad = 0.4 + 0.8 * u(rng);
    const ObjectFrame f = make_object_frame(s);
    const GraspResult r = run(f, g, seed);
    ASSERT_NE(r.status, Status::invalid_input) << r.message;
    const auto surface = sample_surface_camera(s, f, 0.003);
    for (const Grasp& grasp : r.grasps) EXPECT_EQ(parallel_grasp_fault(grasp, f, surface, g), "") << "seed " << seed;
    found += r.grasps.empty() ? 0 : 1;
  }
  EXPECT_GE(found, 12);  // every object is at most 7 cm across its narrow side
}

}  // namespace
