// The extensions of issue 15 (docs/cshape.md): gripper fit and ranking by expected hold.
// Expected answers come from the rendered shapes' dimensions and the gripper's opening.
#include <cshape/synthesizer.hpp>

#include "synthetic_clouds.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cshape {
namespace {

using graspbench::GraspRequest;
using graspbench::GraspResult;
using graspbench::PointCloud;
using graspbench::Status;

// Runs on the test gripper: r1 = 5 cm (a 10 cm opening), r2 = 8 cm, w = 4 cm, no palm.
using synthetic::run;

CShapeConfig all_mode() {
  CShapeConfig c;
  c.mode = Mode::all;
  return c;
}

PointCloud cube(double edge_m, double yaw_rad) {
  return synthetic::render(synthetic::standing_box(Eigen::Vector3d::Constant(edge_m), yaw_rad, 0.7));
}

TEST(CShapeFit, BoxWiderThanTheOpeningInEveryDirectionGivesNoResult) {
  // A 14 cm cube: its narrowest chord (face to face) is 14 cm > 2 r1 - margin = 9 cm.
  for (double yaw : {0.0, 0.4, 0.785}) {
    const PointCloud cloud = cube(0.14, yaw);
    const GraspResult r = run(cloud, all_mode(), 3);
    EXPECT_EQ(r.status, Status::no_result) << "yaw " << yaw;
    EXPECT_TRUE(r.grasps.empty());
    EXPECT_NE(r.message.find("object wider than the opening everywhere"), std::string::npos) << r.message;
    EXPECT_GT(r.diagnostics.values.at("rejected_fit"), 0.0);
    // Without the check the paper's steps accept edge grasps (the C takes an edge between its
    // fingers): the check, not Step 6, is what removes them.
    CShapeConfig off = all_mode();
    off.fit_check = false;
    EXPECT_EQ(run(cloud, off, 3).status, Status::ok) << "yaw " << yaw;
  }
}

TEST(CShapeFit, TheMarginDecidesForAnEightCentimetreCube) {
  // 8 cm: face-on chords fit under 10 cm - 1 cm, but not under 10 cm - 3 cm (every chord of a
  // cube is at least its edge).
  const PointCloud cloud = cube(0.08, 0.3);
  const GraspResult fits = run(cloud, all_mode(), 4);
  ASSERT_EQ(fits.status, Status::ok) << fits.message;
  for (const auto& g : fits.grasps) {
    EXPECT_GE(g.metrics.at("fit_chord_m"), 0.08 - 0.004);  // pixel quantisation at 0.7 m
    EXPECT_LE(g.metrics.at("fit_chord_m"), 0.09);
  }
  CShapeConfig tight = all_mode();
  tight.fit_margin_m = 0.03;
  const GraspResult none = run(cloud, tight, 4);
  EXPECT_EQ(none.status, Status::no_result);
  EXPECT_NE(none.message.find("object wider than the opening everywhere"), std::string::npos) << none.message;
}

TEST(CShapeHold, GravityTermIsOneTopDownAndZeroSideways) {
  // Camera looking horizontally along world +x (optical z = world x, optical y = world -z):
  // a C-shape approaching along the view is horizontal; gravity is world -z = optical +y.
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
  T_world_camera.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  const auto shapes = synthetic::upright_cylinder(0.03, 0.15, 0.6);
  const GraspResult r = run(synthetic::render(shapes), all_mode(), 5, T_world_camera);
  ASSERT_EQ(r.status, Status::ok) << r.message;
  for (const auto& g : r.grasps) {
    const Eigen::Vector3d z_G = g.T_world_grasp.linear().col(2);
    EXPECT_NEAR(g.metrics.at("gravity_cos"), -z_G.z(), 1e-5);
  }
}

TEST(CShapeHold, RankSigmaIsThePapersOrderAndRankHoldSortsByTheModel) {
  const auto shapes = synthetic::mug_like(0.6);
  const PointCloud cloud = synthetic::render(shapes);
  CShapeConfig paper = all_mode();
  paper.rank = Rank::sigma;
  paper.hold_bias = paper.hold_w_variance = paper.hold_w_fit = paper.hold_w_depth = 0.0;
  paper.hold_w_offset_closing = paper.hold_w_gravity = paper.hold_w_support = 0.0;
  paper.hold_w_sigma = 3.0;
  paper.hold_w_offset_approach = -1.0;
  const GraspResult a = run(cloud, paper, 6);
  ASSERT_EQ(a.status, Status::ok) << a.message;
  for (std::size_t i = 1; i < a.grasps.size(); ++i)
    EXPECT_GE(a.grasps[i - 1].metrics.at("sigma_rad"), a.grasps[i].metrics.at("sigma_rad"));
  CShapeConfig hold = paper;
  hold.rank = Rank::hold;
  const GraspResult b = run(cloud, hold, 6);
  ASSERT_EQ(b.grasps.size(), a.grasps.size());  // ranking reorders, never removes
  for (std::size_t i = 1; i < b.grasps.size(); ++i) EXPECT_GE(b.grasps[i - 1].score, b.grasps[i].score);
  // The logistic model by hand for the first grasp: sigma / pi and the approach offset in cm.
  const auto& m = b.grasps.front().metrics;
  const double z = 3.0 * m.at("sigma_rad") / M_PI - 100.0 * m.at("offset_approach_m");
  EXPECT_NEAR(b.grasps.front().score, 1.0 / (1.0 + std::exp(-z)), 1e-9);
}

}  // namespace
}  // namespace cshape
