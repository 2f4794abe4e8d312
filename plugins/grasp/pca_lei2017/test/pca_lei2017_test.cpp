// Known geometry in, known answer out (docs/baselines.md): the parallel-jaw grasp contract
// (graspbench/grasp_contract.hpp) on primitives ray-cast on a table.
#include <pca_lei2017/pca_lei2017.hpp>

#include <graspbench/grasp_contract.hpp>

namespace {

using namespace graspbench;
using namespace graspbench::contract;

ObjectFrameSpec box(const Eigen::Vector3d& size_m, double yaw_rad) {
  ObjectFrameSpec s = box_spec(size_m, yaw_rad, 0.3);
  s.elevation_rad = 1.1;
  return s;
}

// Flat and tall boxes: edges x in [2, 6] cm, y in [6, 16] cm, z in [1.5, 16.5] cm, any yaw and
// azimuth, elevation in [0.5, 1.4] rad; drawn with uniform01 in the order yaw, z, y, x, azimuth,
// elevation (one statement each: argument order is unspecified in C++).
ObjectFrameSpec random_flat_or_tall_box(Rng& rng, std::uint64_t) {
  const double yaw_rad = 2 * M_PI * uniform01(rng);
  const double z = 0.015 + 0.15 * uniform01(rng);
  const double y = 0.06 + 0.1 * uniform01(rng);
  const double x = 0.02 + 0.04 * uniform01(rng);
  ObjectFrameSpec spec = box(Eigen::Vector3d(x, y, z), yaw_rad);
  spec.azimuth_rad = 2 * M_PI * uniform01(rng);
  spec.elevation_rad = 0.5 + 0.9 * uniform01(rng);
  return spec;
}

GraspContract pca_lei2017_contract() {
  GraspContract c = function_contract(&pca_lei2017::synthesize, pca_lei2017::Config{},
                                      GRASPBENCH_SOURCE_DIR "/configs/grippers");
  c.max_approach_z = 1e-9;  // none approaches from below
  c.refusals = {{"robotiq_3f", "", box({0.04, 0.15, 0.02}, 0.0)}};
  c.too_wide = {{"FlatBox10x12x2cm", box({0.10, 0.12, 0.02}, 0.2), ""}};
  // A flat 4 x 15 x 3 cm box seen from above: the first axis is the 15 cm edge, so the hand
  // approaches and closes in the box's 4 x 3 cm cross-section. The partial view (the top and one
  // side) tilts the second and third axes in that section by some angle t, so the closing axis is
  // across the long edge but only near the 4 cm edge, and the width measured is 4 cos t + 3 sin t.
  c.closes.push_back({"AFlatBoxAcrossItsLongEdgeFromAbove", box({0.04, 0.15, 0.03}, 0.5), Eigen::Vector3d::UnitY(),
                      Closing::across, within_deg(5.0),
                      [](const Grasp& best, const ObjectFrameSpec&, const ObjectFrame& f, const GripperModel&) {
                        const Eigen::Vector3d long_edge = f.T_world_object.linear() * Eigen::Vector3d::UnitY();
                        EXPECT_LT(std::abs(best.approach_axis_world().dot(long_edge)), std::sin(5.0 * M_PI / 180.0));
                        const double t = std::acos(-best.approach_axis_world().z());  // tilt from the table normal
                        EXPECT_LT(t, 30.0 * M_PI / 180.0);
                        EXPECT_NEAR(best.metrics.at("object_width_m"), 0.04 * std::cos(t) + 0.03 * std::sin(t), 0.004);
                      }});
  Closes cylinder = lying_cylinder(within_deg(5.0));
  cylinder.spec.yaw_rad = 1.0;
  c.closes.push_back(cylinder);
  c.properties.push_back({"RandomFlatAndTallBoxes", 20, random_flat_or_tall_box,
                          [](const ObjectFrameSpec&, const GripperModel&) { return Expect::either; }});
  return c;
}

GRASPBENCH_GRASP_CONTRACT(PcaLei2017, pca_lei2017_contract);

}  // namespace
