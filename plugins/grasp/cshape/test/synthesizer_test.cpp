// Known geometry in, known answer out: the correctness tests of issue 4 for Steps 2-8.
#include <cshape/synthesizer.hpp>

#include "synthetic_clouds.hpp"

#include <graspbench/gripper.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace cshape {
namespace {

using graspbench::GraspRequest;
using graspbench::GraspResult;
using graspbench::PointCloud;
using graspbench::Status;

using synthetic::run;

CShapeConfig all_mode() {
  CShapeConfig c;
  c.mode = Mode::all;
  c.rank = Rank::sigma;  // the paper's Step 8 (the hold ranking: hold_test.cpp)
  c.max_grasps = 0;
  return c;
}

// ---- Step 2: normals -------------------------------------------------------------------------

TEST(Normals, CylinderNormalsAreRadialAndFaceTheCamera) {
  const auto shapes = synthetic::upright_cylinder(0.03, 0.15, 0.6);
  const PointCloud cloud = synthetic::render(shapes);
  Model model = synthetic::test_model();
  Workspace ws;
  ASSERT_EQ(prepare_points(model, cloud, ws), "");
  compute_downsampled_normals(model, ws, Eigen::Vector3f::Zero());
  ASSERT_GT(ws.normals.size(), 20u);
  const Eigen::Isometry3d& T = shapes[0].T_camera_shape;
  const Eigen::Vector3d axis = T.linear().col(2);
  int lateral = 0;
  for (const auto& s : ws.normals) {
    const Eigen::Vector3d p = s.p_camera.cast<double>(), n = s.n_camera.cast<double>();
    EXPECT_GT(n.dot(-p), 0.0);  // eq. (5) orientation: n . (p_c - p) > 0 with p_c = 0
    const Eigen::Vector3d local = T.inverse() * p;
    if (std::abs(local.z()) < 0.06 && std::hypot(local.x(), local.y()) > 0.029) {
      // On the lateral surface, away from the rims: normal perpendicular to the axis.
      EXPECT_LT(std::abs(n.dot(axis)), 0.1) << p.transpose();
      ++lateral;
    }
  }
  EXPECT_GT(lateral, 10);
}

// ---- Steps 4-8 on whole objects ------------------------------------------------------------

TEST(CShape, ThinCylinderIsGraspedAcrossItsAxis) {
  // Radius 3 cm < r1 = 5 cm: the C-shape closes across the cylinder, never along it.
  const auto shapes = synthetic::upright_cylinder(0.03, 0.15, 0.6);
  const PointCloud cloud = synthetic::render(shapes);
  const Eigen::Vector3d axis = shapes[0].T_camera_shape.linear().col(2);
  CShapeConfig paper;  // the paper's outline and Step 8
  paper.mode = Mode::first;
  paper.rank = Rank::sigma;
  for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
    const GraspResult r = run(cloud, paper, seed);
    ASSERT_EQ(r.status, Status::ok) << r.message;
    ASSERT_FALSE(r.grasps.empty());
    const auto& g = r.grasps.front();
    EXPECT_LT(std::abs(g.closing_axis_world().dot(axis)), std::sin(10.0 * M_PI / 180.0))
        << "seed " << seed << " closing " << g.closing_axis_world().transpose();
    EXPECT_NEAR(g.T_world_grasp.linear().determinant(), 1.0, 1e-9);
    // A side grasp wraps the cylinder: the centre lies within r1 - R of the axis (the cross-section
    // fits in the inner circle). (First mode may also take the top disc, 6 cm < 2 r1, from above.)
    if (std::abs(g.approach_axis_world().dot(axis)) < 0.3) {
      const Eigen::Vector3d c = shapes[0].T_camera_shape.inverse() * g.centre_world();
      EXPECT_LT(std::hypot(c.x(), c.y()), 0.05 - 0.03 + 0.003) << "seed " << seed;
    }
    // The approach (+z_G) points away from the camera.
    EXPECT_GT(g.approach_axis_world().dot(g.centre_world()), 0.0);
  }
}

TEST(CShape, AllModeRanksBySigmaAndBestClosesAcrossTheCylinder) {
  const auto shapes = synthetic::upright_cylinder(0.03, 0.15, 0.6);
  const PointCloud cloud = synthetic::render(shapes);
  const Eigen::Vector3d axis = shapes[0].T_camera_shape.linear().col(2);
  const GraspResult r = run(cloud, all_mode(), 7);
  ASSERT_EQ(r.status, Status::ok) << r.message;
  ASSERT_GT(r.grasps.size(), 5u);
  for (std::size_t i = 1; i < r.grasps.size(); ++i) EXPECT_GE(r.grasps[i - 1].score, r.grasps[i].score);
  EXPECT_LT(std::abs(r.grasps.front().closing_axis_world().dot(axis)), std::sin(10.0 * M_PI / 180.0));
  EXPECT_GT(r.grasps.front().score, 3.0);  // sides along the axis, perpendicular to the closing
  EXPECT_EQ(r.diagnostics.values.at("normals_tried"), r.diagnostics.values.at("normals_downsampled"));
}

/// p (C-shape frame) lies inside C_c by more than tol: inside the C-shape shrunk by tol on every
/// boundary (width, both circles, and the opening C_red grown by tol).
bool inside_by(const CShapeDims& g, const Eigen::Vector3d& p, double tol) {
  if (std::abs(p.x()) > 0.5 * g.width_m - tol) return false;
  const double rho = std::hypot(p.y(), p.z());
  if (rho < g.r1_m + tol || rho > g.r2_m - tol) return false;
  if (std::abs(p.y()) <= g.r1_m + tol && p.z() <= tol && p.z() >= -g.r2_m - tol) return false;
  return true;
}

/// Samples the solid box (camera frame) on a grid.
std::vector<Eigen::Vector3d> box_volume(const synthetic::Primitive& box, double step) {
  std::vector<Eigen::Vector3d> pts;
  for (double x = -box.size.x(); x <= box.size.x() + 1e-9; x += step)
    for (double y = -box.size.y(); y <= box.size.y() + 1e-9; y += step)
      for (double z = -box.size.z(); z <= box.size.z() + 1e-9; z += step)
        pts.push_back(box.T_camera_shape * Eigen::Vector3d(x, y, z));
  return pts;
}

TEST(CShape, BoxWiderThanTheOpeningIsNeverGraspedAcrossThatSide) {
  // 4 cm x 18 cm x 12 cm box: the 18 cm side exceeds 2 r2 = 16 cm, so no C-shape fits across it.
  // The whole box (hidden back included) must stay out of every returned C-shape. The 18 cm side
  // runs away from the camera (yaw 0) or nearly so: with the camera 20 deg above, a C-shape over
  // the top whose finger must pass behind the box's far face goes through C_unseen.
  const Eigen::Vector3d size(0.04, 0.18, 0.12);
  for (double yaw : {0.0, 0.25}) {
    const auto shapes = synthetic::standing_box(size, yaw, 0.6);
    const PointCloud cloud = synthetic::render(shapes);
    const GraspResult r = run(cloud, all_mode(), 3);
    ASSERT_EQ(r.status, Status::ok) << r.message;
    const Eigen::Vector3d wide = shapes[0].T_camera_shape.linear().col(1);  // local y: 18 cm
    const auto volume = box_volume(shapes[0], 0.004);
    const auto g = synthetic::test_dims();
    int middle = 0;
    for (const auto& grasp : r.grasps) {
      // Away from the box's ends the C cannot reach round an end, so it must close across the
      // 4 cm side (near the ends it may take a corner, which the check below keeps honest).
      const Eigen::Vector3d c_box = shapes[0].T_camera_shape.inverse() * grasp.centre_world();
      if (std::abs(c_box.y()) < 0.09 - 0.05 - 0.02) {
        // Diagonals across the 4 cm side fit up to ~55 deg (4 cm / cos a + w tan a <= 2 r1);
        // the wide side itself (within 30 deg of it) never does.
        EXPECT_LT(std::abs(grasp.closing_axis_world().dot(wide)), std::cos(30.0 * M_PI / 180.0))
            << "yaw " << yaw << " closing " << grasp.closing_axis_world().transpose();
        ++middle;
      }
      // And no point of the true box is deeper than 3 mm (the geometry leaf) inside C_c (eq. 1).
      const Eigen::Isometry3d T_grasp_camera = grasp.T_world_grasp.inverse();
      int inside = 0;
      for (const auto& p : volume) {
        const Eigen::Vector3d q = T_grasp_camera * p;  // grasp frame; C-frame = (-x, y, -z)
        if (inside_by(g, Eigen::Vector3d(-q.x(), q.y(), -q.z()), 0.003)) ++inside;
      }
      EXPECT_EQ(inside, 0) << "yaw " << yaw << " grasp at " << grasp.centre_world().transpose();
    }
    EXPECT_GT(middle, 0) << "yaw " << yaw << ": no grasp across the middle of the box";
  }
}

TEST(CShape, SphereLargerThanTheCShapeGivesNoResultWithTheReason) {
  // R = 10 cm > r1: the surface is flatter than the inner circle everywhere, so the closed back
  // of every C-shape hits it beside the first contact. (A large box is not such a case: the
  // C-shape can take one of its edges between the fingers, at a low sigma.)
  synthetic::Primitive ball;
  ball.kind = synthetic::Primitive::sphere;
  ball.size = Eigen::Vector3d(0.1, 0, 0);
  ball.T_camera_shape.translation() = Eigen::Vector3d(0, 0, 0.8);
  const PointCloud cloud = synthetic::render({ball});
  const GraspResult r = run(cloud, CShapeConfig{}, 1);
  EXPECT_EQ(r.status, Status::no_result);
  EXPECT_TRUE(r.grasps.empty());
  EXPECT_NE(r.message.find("no grasp after"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("collide"), std::string::npos) << r.message;
  EXPECT_GT(r.diagnostics.values.at("rejected_collision"), 0.0);
}

TEST(CShape, NarrowBoxSideGivesParallelSidesAndSigmaNearPi) {
  const auto shapes = synthetic::standing_box(Eigen::Vector3d(0.05, 0.05, 0.14), 0.0, 0.6);
  const PointCloud cloud = synthetic::render(shapes);
  const GraspResult r = run(cloud, all_mode(), 5);
  ASSERT_EQ(r.status, Status::ok) << r.message;
  EXPECT_GT(r.grasps.front().metrics.at("sigma_rad"), M_PI - 0.05);
  // Straight sides: v is pixel quantisation only (< 0.4 mm per side point).
  EXPECT_LT(r.grasps.front().metrics.at("variance_m"), 16 * 0.0004);
}

// ---- Step 4, eq. (6): the unseen part ---------------------------------------------------------

// A capsule lying along the view axis, seen end-on: a round cap of radius kCapsuleR_m at
// kCapsuleDistance_m, whose 15 cm body hides behind it.
constexpr double kCapsuleR_m = 0.03, kCapsuleDistance_m = 0.5;
PointCloud render_end_on_capsule() {
  synthetic::Primitive cap;
  cap.kind = synthetic::Primitive::sphere;
  cap.size = Eigen::Vector3d(kCapsuleR_m, 0, 0);
  cap.T_camera_shape.translation() = Eigen::Vector3d(0, 0, kCapsuleDistance_m);
  synthetic::Primitive body;
  body.kind = synthetic::Primitive::cylinder;
  body.size = Eigen::Vector3d(kCapsuleR_m, 0.075, 0);
  body.T_camera_shape.translation() = Eigen::Vector3d(0, 0, kCapsuleDistance_m + 0.075);
  return synthetic::render({cap, body});
}

TEST(CShape, CandidateThroughTheHiddenBackIsRejectedOnlyWithTheUnseenPart) {
  // A capsule lying along the view axis: its round cap (R = 3 cm) is all the camera sees; the
  // 15 cm body hides behind it. Approaching the cap's rim sideways, with the closing axis along
  // the view, one finger goes straight through the hidden body.
  const double R = kCapsuleR_m, d = kCapsuleDistance_m;
  const PointCloud cloud = render_end_on_capsule();
  ASSERT_GT(cloud.size(), 1000u);

  const double phi = 20.0 * M_PI / 180.0;  // normal tilted 20 deg towards the camera: visible
  const Eigen::Vector3f n(float(std::cos(phi)), 0.0f, float(-std::sin(phi)));
  const Eigen::Vector3f p_analytic = Eigen::Vector3f(0, 0, float(d)) + float(R) * n;
  const Eigen::Vector3f x_axis = Eigen::Vector3f::UnitY();  // Y_c = n x X_c ~ along the view

  Reject reject[2];
  for (int on = 0; on < 2; ++on) {
    CShapeConfig config;
    config.unseen_enabled = on == 1;
    Model model = synthetic::test_model(config);
    Workspace ws;
    ASSERT_EQ(prepare_points(model, cloud, ws), "");
    compute_downsampled_normals(model, ws, Eigen::Vector3f::Zero());
    build_unseen(model, ws, std::nullopt);
    if (on) {
      EXPECT_GT(ws.boundary.size(), 30u);
      EXPECT_GT(ws.unseen.size(), 30u * 10u);
    } else {
      EXPECT_TRUE(ws.unseen.empty());
    }
    // The nearest cloud point to the analytic rim point is the sample point.
    std::size_t best = 0;
    for (std::size_t i = 0; i < ws.points.size(); ++i)
      if ((ws.points[i] - p_analytic).norm() < (ws.points[best] - p_analytic).norm()) best = i;
    gather_local(model, ws, ws.points[best], n, &x_axis);
    reject[on] = evaluate_candidate(model, ws, 0.0).reject;
  }
  EXPECT_NE(reject[0], Reject::collision) << "the visible cap alone fits in the C-shape";
  EXPECT_EQ(reject[1], Reject::collision) << "C_unseen stands in for the hidden body";
}

TEST(CShape, UnseenPartKeepsEveryGraspOutOfTheHiddenBody) {
  // The capsule seen end-on again, over every normal: without C_unseen some returned C-shapes cut
  // through the hidden body; with it none does (beyond 3 mm, the geometry leaf).
  const double R = kCapsuleR_m, d = kCapsuleDistance_m;
  const PointCloud cloud = render_end_on_capsule();
  std::vector<Eigen::Vector3d> volume;  // the solid body behind the cap
  for (double x = -R; x <= R; x += 0.004)
    for (double y = -R; y <= R; y += 0.004)
      for (double z = d; z <= d + 0.15; z += 0.004)
        if (x * x + y * y <= R * R) volume.emplace_back(x, y, z);
  const auto g = synthetic::test_dims();
  int penetrating[2] = {0, 0};
  std::size_t grasps[2] = {0, 0};
  for (int on = 0; on < 2; ++on) {
    CShapeConfig config = all_mode();
    config.unseen_enabled = on == 1;
    const GraspResult r = run(cloud, config, 4);
    grasps[on] = r.grasps.size();
    for (const auto& grasp : r.grasps) {
      const Eigen::Isometry3d T = grasp.T_world_grasp.inverse();
      for (const auto& p : volume) {
        const Eigen::Vector3d q = T * p;
        if (inside_by(g, Eigen::Vector3d(-q.x(), q.y(), -q.z()), 0.003)) { ++penetrating[on]; break; }
      }
    }
  }
  EXPECT_GT(grasps[0], grasps[1]);
  EXPECT_GT(penetrating[0], 0) << "without C_unseen some grasps should cut the hidden body";
  EXPECT_EQ(penetrating[1], 0) << "of " << grasps[1] << " grasps with C_unseen";
  EXPECT_GT(grasps[1], 0u);  // the cap can still be taken from the front
}

TEST(Unseen, RaysStopAtTheTablePlane) {
  const auto shapes = synthetic::upright_cylinder(0.03, 0.15, 0.6);
  const PointCloud cloud = synthetic::render(shapes);
  Model model = synthetic::test_model();
  Workspace ws;
  ASSERT_EQ(prepare_points(model, cloud, ws), "");
  compute_downsampled_normals(model, ws, Eigen::Vector3f::Zero());
  // Table plane through the cylinder's bottom, normal = up (towards the camera).
  const Eigen::Isometry3d& T = shapes[0].T_camera_shape;
  const Eigen::Vector3d up = T.linear().col(2);
  const Eigen::Vector3d bottom = T * Eigen::Vector3d(0, 0, -0.075);
  const Eigen::Vector4d plane(up.x(), up.y(), up.z(), -up.dot(bottom));
  build_unseen(model, ws, plane);
  ASSERT_FALSE(ws.unseen.empty());
  for (const auto& q : ws.unseen) EXPECT_GE(plane.head<3>().dot(q.cast<double>()) + plane[3], -1e-6);
}

// ---- Step 5, eq. (7) by hand --------------------------------------------------------------------

TEST(CShape, CentreMatchesEquationSevenByHand) {
  // Sample point P = (0, 0, 0.5), normal towards the camera n = (0, 0, -1), X_c = camera x, so
  // Y_c = n x X_c = (0, -1, 0): a point at P + (dx, dy, dz) has C-shape coordinates
  // (x, y, z) = (dx, -dy, -dz).
  //   a: (0, 0, 0)             -> Z = 0 - sqrt(r1^2 - 0)            = -0.05
  //   b: (0.01, 0.02, 0.01)    -> Z = 0.01 - sqrt(0.0025 - 0.0004)  = -0.0358258
  //   c: (0, -0.03, 0)         -> Z = 0 - sqrt(0.0025 - 0.0009)     = -0.04
  //   d: x = 0.05 > w/2: outside the slab, ignored although it would be the highest
  //   e: y = 0.06 >= r1: outside the opening, no intersection
  // Z_c,max = max(-0.05, -0.0358258, -0.04) = -0.0358258.
  const Eigen::Vector3f P(0, 0, 0.5f);
  const std::vector<Eigen::Vector3f> offsets = {
      {0, 0, 0}, {0.01f, -0.02f, -0.01f}, {0, 0.03f, 0}, {0.05f, 0, -0.04f}, {0, -0.06f, -0.002f}};
  const double expected = 0.01 - std::sqrt(0.0025 - 0.0004);
  for (CentreMethod method : {CentreMethod::hull, CentreMethod::direct}) {
    CShapeConfig config;
    config.centre_method = method;
    config.unseen_enabled = false;
    Model model = synthetic::test_model(config);
    Workspace ws;
    for (const auto& o : offsets) ws.geometry.push_back(P + o);  // the cloud Steps 4-7 test
    const Eigen::Vector3f n(0, 0, -1), X(1, 0, 0);
    gather_local(model, ws, P, n, &X);
    const Candidate cand = evaluate_candidate(model, ws, 0.0);
    EXPECT_NEAR(cand.centre_z_m, expected, 1e-6);
    EXPECT_NEAR(cand.y_axis_camera.y(), -1.0, 1e-6);
  }
}

TEST(CShape, HullAndDirectCentresAgreeOnObjects) {
  const PointCloud cloud = synthetic::render(synthetic::mug_like(0.55));
  CShapeConfig hull = all_mode(), direct = all_mode();
  direct.centre_method = CentreMethod::direct;
  const GraspResult a = run(cloud, hull, 2), b = run(cloud, direct, 2);
  ASSERT_EQ(a.status, Status::ok) << a.message;
  ASSERT_EQ(a.grasps.size(), b.grasps.size());
  for (std::size_t i = 0; i < a.grasps.size(); ++i)
    EXPECT_NEAR(a.grasps[i].metrics.at("cshape_centre_z_m"), b.grasps[i].metrics.at("cshape_centre_z_m"), 1e-5);
}

// ---- determinism, frames and input checks --------------------------------------------------------

TEST(CShape, SameSeedGivesTheSameGrasp) {
  std::mt19937_64 noise_rng(11);
  const PointCloud cloud = synthetic::render(synthetic::mug_like(0.55), {}, 0.001, &noise_rng);
  // Sampling mode (the default) with most of the 303 down-sampled normals drawn: the draw is
  // exercised, and the noisy mug's few collision-free C-shapes (about 1 in 150) are among them.
  CShapeConfig sampled;
  sampled.sample_normals = 256;
  const GraspResult a = run(cloud, sampled, 42), b = run(cloud, sampled, 42);
  ASSERT_EQ(a.status, Status::ok) << a.message;
  ASSERT_EQ(a.grasps.size(), b.grasps.size());
  for (std::size_t i = 0; i < a.grasps.size(); ++i) {
    EXPECT_TRUE(a.grasps[i].T_world_grasp.matrix() == b.grasps[i].T_world_grasp.matrix());
    EXPECT_EQ(a.grasps[i].score, b.grasps[i].score);
    EXPECT_EQ(a.grasps[i].metrics, b.grasps[i].metrics);
  }
  // A reused (warm) workspace gives the same numbers as a fresh one.
  Model model = synthetic::test_model(sampled);
  Workspace ws;
  const auto gripper = synthetic::test_gripper();
  GraspRequest req;
  req.object_cloud_camera = &cloud;
  req.gripper = &gripper;
  for (int k = 0; k < 2; ++k) {
    graspbench::Rng rng(42);
    const GraspResult c = synthesize(model, ws, req, rng);
    ASSERT_EQ(c.grasps.size(), a.grasps.size());
    EXPECT_TRUE(c.grasps.front().T_world_grasp.matrix() == a.grasps.front().T_world_grasp.matrix());
  }
}

TEST(CShape, GraspsAreReturnedInTheWorldFrame) {
  const PointCloud cloud = synthetic::render(synthetic::upright_cylinder(0.03, 0.15, 0.6));
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
  T_world_camera.rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, 1.0, -0.3).normalized()));
  T_world_camera.translation() = Eigen::Vector3d(0.4, -0.2, 1.1);
  // The paper's ranking: the hold ranking's gravity term depends on T_world_camera by design.
  CShapeConfig paper;
  paper.rank = Rank::sigma;
  const GraspResult cam = run(cloud, paper, 9);
  const GraspResult world = run(cloud, paper, 9, T_world_camera);
  ASSERT_EQ(cam.status, Status::ok);
  ASSERT_EQ(world.grasps.size(), cam.grasps.size());
  EXPECT_TRUE(world.grasps.front().T_world_grasp.isApprox(T_world_camera * cam.grasps.front().T_world_grasp, 1e-9));
}

TEST(CShape, EmptyTinyAndNanCloudsAreInvalidInput) {
  PointCloud empty;
  GraspResult r = run(empty, CShapeConfig{}, 1);
  EXPECT_EQ(r.status, Status::invalid_input);
  EXPECT_NE(r.message.find("empty"), std::string::npos) << r.message;

  PointCloud tiny;
  for (int i = 0; i < 5; ++i) tiny.points.emplace_back(0.01f * i, 0.0f, 0.5f);
  r = run(tiny, CShapeConfig{}, 1);
  EXPECT_EQ(r.status, Status::invalid_input);
  EXPECT_NE(r.message.find("5 finite points"), std::string::npos) << r.message;

  PointCloud nan;
  const float q = std::numeric_limits<float>::quiet_NaN();
  nan.points.assign(1000, Eigen::Vector3f(q, q, q));
  r = run(nan, CShapeConfig{}, 1);
  EXPECT_EQ(r.status, Status::invalid_input);
  EXPECT_NE(r.message.find("no finite point"), std::string::npos) << r.message;

  // NaNs mixed into a good cloud are dropped, not fatal.
  PointCloud mixed = synthetic::render(synthetic::upright_cylinder(0.03, 0.15, 0.6));
  mixed.points.insert(mixed.points.begin(), 50, Eigen::Vector3f(q, q, q));
  r = run(mixed, CShapeConfig{}, 1);
  EXPECT_EQ(r.status, Status::ok) << r.message;
}

TEST(CShape, MissingGripperDimensionsAreReported) {
  CShapeDims dims;
  graspbench::GripperModel parallel;
  parallel.name = "jaw";
  parallel.type = graspbench::GripperType::parallel_jaw;
  EXPECT_NE(resolve_dims(CShapeConfig{}, &parallel, &dims).find("unknown"), std::string::npos);
  EXPECT_NE(resolve_dims(CShapeConfig{}, nullptr, &dims).find("no gripper"), std::string::npos);
  CShapeConfig overrides;
  overrides.r1_m = 0.04;
  overrides.r2_m = 0.06;
  overrides.width_m = 0.03;
  EXPECT_EQ(resolve_dims(overrides, &parallel, &dims), "");
  EXPECT_EQ(dims.r1_m, 0.04);
  overrides.r2_m = 0.03;
  EXPECT_NE(resolve_dims(overrides, nullptr, &dims).find("r1 < r2"), std::string::npos);
}

TEST(CShape, ReadsItsOwnGripperSectionStrictly) {
  graspbench::GripperModel g = synthetic::test_gripper();
  g.source_file = "grippers/x.yaml";
  CShapeDims dims;
  ASSERT_EQ(resolve_dims(CShapeConfig{}, &g, &dims), "");
  EXPECT_EQ(dims.r1_m, synthetic::test_dims().r1_m);
  EXPECT_EQ(dims.r2_m, synthetic::test_dims().r2_m);
  EXPECT_EQ(dims.width_m, g.width_m);  // not in the section: the fingers' width
  auto problem = [&](const std::string& section) {
    graspbench::GripperModel bad = g;
    graspbench::set_plugin_section(&bad, "cshape", section);
    return resolve_dims(CShapeConfig{}, &bad, &dims);
  };
  const std::string unknown = problem("{r1_m: 0.05, r2_m: 0.08, r3_m: 0.1}");
  EXPECT_NE(unknown.find("grippers/x.yaml"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("r3_m"), std::string::npos) << unknown;
  EXPECT_NE(problem("{r1_m: 0.05, r2_m: 0.04}").find("plugins.cshape.r2_m"), std::string::npos);
  // The C's opening 2 r1 cannot exceed the hand's: 0.12 > max_opening_m = 0.10.
  EXPECT_NE(problem("{r1_m: 0.06, r2_m: 0.08}").find("max_opening_m"), std::string::npos);
  EXPECT_NE(problem("{r1_m: 0.05, r2_m: 0.08, width_m: 0.05}").find("fingers.width_m"), std::string::npos);
}

TEST(CShape, ReportsDiagnosticsAndStepTimes) {
  const PointCloud cloud = synthetic::render(synthetic::mug_like(0.55));
  const GraspResult r = run(cloud, all_mode(), 1);
  const auto& v = r.diagnostics.values;
  for (const char* key : {"normals_tried", "candidates", "rejected_collision", "rejected_no_contact",
                          "rejected_geometry", "valid_grasps", "boundary_points", "unseen_points"})
    EXPECT_EQ(v.count(key), 1u) << key;
  EXPECT_EQ(v.at("candidates"), v.at("rejected_collision") + v.at("rejected_no_contact") +
                                    v.at("rejected_geometry") + v.at("rejected_approach_angle") +
                                    v.at("rejected_table") + v.at("rejected_palm") +
                                    v.at("rejected_sweep") + v.at("rejected_fit") + v.at("valid_grasps"));
  std::vector<std::string> steps;
  for (const auto& [name, s] : r.diagnostics.step_times_s) {
    steps.push_back(name);
    EXPECT_GE(s, 0.0);
  }
  for (const char* step : {"step2_normals", "step3_downsample", "step4_unseen", "step5_centre",
                           "step6_collision", "ext_fit", "step7_geometry", "step8_force_balance",
                           "ext_reach", "total"})
    EXPECT_NE(std::find(steps.begin(), steps.end(), step), steps.end()) << step;
}

}  // namespace
}  // namespace cshape
