// Known geometry in, known answer out (docs/baselines.md): the parallel-jaw grasp contract
// (graspbench/grasp_contract.hpp) on primitives ray-cast on a table, and what GPD's own labels say.
#include <gpd_geometric/gpd_geometric.hpp>

#include <graspbench/grasp_contract.hpp>
#include <graspbench/parallel_jaw.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace graspbench;
using namespace graspbench::contract;

GripperModel franka() { return load_gripper(GRASPBENCH_SOURCE_DIR "/configs/grippers/franka_hand_like.yaml"); }

GraspResult run(const ObjectFrame& f, const GripperModel& g, std::uint64_t seed = 1, int samples = 60) {
  gpd_geometric::Config c;
  c.num_samples = samples;
  return synthesize_on(&gpd_geometric::synthesize, c, f, g, seed);
}

// The antipodal test's resolution: the friction cone plus the error of PCA normals on a rendered
// view (a few degrees).
double cone_rad(const GripperModel&) { return (gpd_geometric::Config{}.friction_coeff + 5.0) * M_PI / 180.0; }

GraspContract gpd_geometric_contract() {
  GraspContract c;
  c.run = [](const ObjectFrame& f, const GripperModel& g, std::uint64_t seed) { return run(f, g, seed); };
  c.grippers_dir = GRASPBENCH_SOURCE_DIR "/configs/grippers";
  c.refusals = {{"lacquey_fetch", "parallel_jaw", ObjectFrameSpec{}}};
  c.too_wide.clear();  // GPD's candidate stage keeps half-antipodal pinches: its own test below
  // The only pair of opposite faces within an 8 cm opening are the 12 x 10 cm faces 5 cm apart. One
  // view shows at most one of them (full antipodal labels need both), so the best hand is half
  // antipodal with its closing axis within the cone of the narrow side's normal.
  c.closes.push_back(narrow_box(cone_rad, [](const Grasp& best, const ObjectFrameSpec&, const ObjectFrame&,
                                             const GripperModel&) {
    EXPECT_GE(best.metrics.at("antipodal_label"), 1.0);
  }));
  // An upright 6 cm cylinder: surface normals are radial, so an antipodal hand closes across the axis.
  ObjectFrameSpec upright = cylinder_spec(0.06, 0.18, false);
  upright.elevation_rad = 0.5;
  c.closes.push_back({"AnUprightCylinderAcrossItsAxis", upright, Eigen::Vector3d::UnitZ(), Closing::across, cone_rad, {}});
  return c;
}

GRASPBENCH_GRASP_CONTRACT(GpdGeometric, gpd_geometric_contract);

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

// Over random boxes and cylinders and views: GPD checks hands against the points it sees, so no
// returned hand holds a seen point or reaches below the table, every one has seen points between
// its fingers, and the same seed gives the same hands.
TEST(GpdGeometric, PropertyHandsClearTheSeenCloudAndHoldItOverSeeds) {
  const GripperModel g = franka();
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    Rng rng(seed);
    const ObjectFrame f = make_object_frame(random_box_or_cylinder_spec(rng, seed));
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
