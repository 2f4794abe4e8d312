// The reachability extension (beyond the paper; docs/cshape.md, "Extension: reachability"):
// table, approach angle, palm and approach sweep, with known answers worked by hand.
#include <cshape/synthesizer.hpp>

#include "synthetic_clouds.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace cshape {
namespace {

using graspbench::GraspRequest;
using graspbench::GraspResult;
using graspbench::PointCloud;

// Lacquey Fetch-like gripper (configs/grippers/lacquey_fetch.yaml): r1 5 cm, r2 8 cm, w 4 cm,
// palm 9 x 7 x 6 cm whose face is 5.5 cm behind the grasp centre.
Model lacquey_model(bool with_palm = true) {
  Model m;
  m.config.unseen_enabled = false;
  m.dims.r1_m = 0.05;
  m.dims.r2_m = 0.08;
  m.dims.width_m = 0.04;
  if (with_palm) {
    m.dims.palm_size_m = Eigen::Vector3d(0.09, 0.07, 0.06);
    m.dims.palm_offset_m = 0.055;
  }
  return m;
}

// Camera frame: +z forward, y down. A horizontal table `height_m` below the optical axis:
// n = (0, -1, 0) (towards the camera, which is above it), n.p + d = 0 at y = height_m.
Eigen::Vector4d table_below_camera(double height_m) { return Eigen::Vector4d(0, -1, 0, height_m); }

// Points on an axis-aligned rectangle of the camera frame at 2 mm spacing (integer steps, so the
// edges are exact): the face `fixed_axis` = `fixed`, the other two axes over the given ranges.
void add_face(std::vector<Eigen::Vector3f>& out, int fixed_axis, double fixed, double a0, double a1,
              double b0, double b1) {
  const double step = 0.002;
  const int na = int(std::lround((a1 - a0) / step)), nb = int(std::lround((b1 - b0) / step));
  const int ia = fixed_axis == 0 ? 1 : 0, ib = fixed_axis == 2 ? 1 : 2;
  for (int i = 0; i <= na; ++i)
    for (int j = 0; j <= nb; ++j) {
      Eigen::Vector3f p;
      p[fixed_axis] = float(fixed);
      p[ia] = float(a0 + i * step);
      p[ib] = float(b0 + j * step);
      out.push_back(p);
    }
}

Candidate evaluate(const Model& model, const std::vector<Eigen::Vector3f>& seen,
                   const std::vector<Eigen::Vector3f>& unseen, const std::optional<Eigen::Vector4d>& table,
                   const Eigen::Vector3f& P, const Eigen::Vector3f& n, const Eigen::Vector3f& X) {
  Workspace ws;
  ws.geometry = seen;
  ws.unseen = unseen;
  ws.table_plane_camera = table;
  gather_local(model, ws, P, n, &X);
  return evaluate_candidate(model, ws, 0.0);
}

// ---- Table -----------------------------------------------------------------------------------

// The front face (z = 0.48) of a box standing on a table 5 cm below the optical axis, 8 cm wide
// and 6 cm tall (y from -0.01 to the table at 0.05). The C-shape approaches horizontally along
// +z onto the face's centre P = (0, 0.02, 0.48), 3 cm above the table.
struct FrontFace {
  std::vector<Eigen::Vector3f> points;
  Eigen::Vector4d table = table_below_camera(0.05);
  Eigen::Vector3f P{0.0f, 0.02f, 0.48f}, n{0.0f, 0.0f, -1.0f};
  FrontFace() { add_face(points, 2, 0.48, -0.04, 0.04, -0.01, 0.05); }
};

TEST(Reach, HorizontalApproachWithAFingerThroughTheTableIsRejectedOnlyWithTheTableCheck) {
  // X_c = camera x (horizontal): Y_c = n x X_c = (0, -1, 0), the fingers close vertically.
  // Step 5: the face spans |y| <= 0.03 in the slab, so Z_c,max = -sqrt(r1^2 - 0.03^2) = -0.04;
  // the centre is 3 cm above the table and the lower finger (C_c's hull reaches r2 = 8 cm along
  // -Y_c) goes 5 cm below it: table distance 0.03 - 0.08 = -0.05 (palm: 0.03 - 0.035).
  const FrontFace f;
  const Eigen::Vector3f X(1, 0, 0);
  Model model = lacquey_model();
  model.config.reach_table_check = false;
  const Candidate off = evaluate(model, f.points, {}, f.table, f.P, f.n, X);
  EXPECT_EQ(off.reject, Reject::none);
  EXPECT_NEAR(off.centre_z_m, -0.04, 1e-6);
  EXPECT_NEAR(off.sigma_rad, M_PI, 1e-3);  // a good grasp by the paper's own measure
  model.config.reach_table_check = true;
  const Candidate on = evaluate(model, f.points, {}, f.table, f.P, f.n, X);
  EXPECT_EQ(on.reject, Reject::table);
  EXPECT_NEAR(on.table_distance_m, -0.05, 1e-5);
  // Without a table plane in the request there is nothing to check.
  EXPECT_EQ(evaluate(model, f.points, {}, std::nullopt, f.P, f.n, X).reject, Reject::none);
}

TEST(Reach, HorizontalApproachWithThePalmThroughTheTableIsRejectedOnlyWithThePalm) {
  // X_c vertical (camera y): the fingers close horizontally; the slab is |dy| <= 2 cm of the face,
  // which spans |y| <= 4 cm: Z_c,max = -sqrt(r1^2 - 0.04^2) = -0.03. Centre 3 cm above the table;
  // the fingers reach w/2 = 2 cm down (1 cm clearance, above the 5 mm required), the palm
  // 9/2 = 4.5 cm: 1.5 cm through the table.
  const FrontFace f;
  const Eigen::Vector3f X(0, 1, 0);
  const Candidate with_palm = evaluate(lacquey_model(true), f.points, {}, f.table, f.P, f.n, X);
  EXPECT_EQ(with_palm.reject, Reject::table);
  EXPECT_NEAR(with_palm.table_distance_m, 0.03 - 0.045, 1e-5);
  const Candidate fingers_only = evaluate(lacquey_model(false), f.points, {}, f.table, f.P, f.n, X);
  EXPECT_EQ(fingers_only.reject, Reject::none);
  EXPECT_NEAR(fingers_only.table_distance_m, 0.03 - 0.02, 1e-5);
  // The clearance is a declared threshold: demanding 2 cm rejects the fingers too.
  Model strict = lacquey_model(false);
  strict.config.reach_table_clearance_m = 0.02;
  EXPECT_EQ(evaluate(strict, f.points, {}, f.table, f.P, f.n, X).reject, Reject::table);
}

// The seen top face (y = 0.18, 12 cm above a table at y = 0.3) and front face (z = 0.47) of a
// 6 x 6 x 12 cm box; the C-shape comes straight down onto the top face's centre.
struct TopDown {
  std::vector<Eigen::Vector3f> points;
  Eigen::Vector4d table = table_below_camera(0.3);
  Eigen::Vector3f P{0.0f, 0.18f, 0.5f}, n{0.0f, -1.0f, 0.0f}, X{1.0f, 0.0f, 0.0f};
  TopDown() {
    add_face(points, 1, 0.18, -0.03, 0.03, 0.47, 0.53);
    add_face(points, 2, 0.47, -0.03, 0.03, 0.18, 0.30);
  }
  /// A point `above_m` over the top face along n, beside the slab (x = 3.5 cm > w/2).
  Eigen::Vector3f beside(double above_m, double dz = 0.0) const {
    return Eigen::Vector3f(0.035f, float(0.18 - above_m), float(0.5 + dz));
  }
};

TEST(Reach, TopDownGraspOnAnObjectIsUnaffected) {
  // Z_c,max = -0.04 (|y| = 3 cm edges): centre 8 cm above the table. C_c's lowest points are its
  // tips at sqrt(r2^2 - r1^2) = 6.245 cm below the centre: 1.755 cm clearance. Approach straight
  // down: elevation -pi/2, and the grasp pose (not the pre-grasp) is the lowest of the sweep.
  const TopDown t;
  Model model = lacquey_model();
  const Candidate on = evaluate(model, t.points, {}, t.table, t.P, t.n, t.X);
  model.config.reach_table_check = model.config.reach_palm_check = model.config.reach_sweep_check = false;
  model.config.reach_max_approach_elevation_rad = M_PI / 2;
  const Candidate off = evaluate(model, t.points, {}, t.table, t.P, t.n, t.X);
  ASSERT_EQ(off.reject, Reject::none);
  EXPECT_EQ(on.reject, Reject::none);
  EXPECT_NEAR(on.table_distance_m, 0.08 - std::sqrt(0.08 * 0.08 - 0.05 * 0.05), 1e-5);
  EXPECT_NEAR(on.approach_elevation_rad, -M_PI / 2, 1e-6);
  EXPECT_EQ(on.centre_z_m, off.centre_z_m);
  EXPECT_EQ(on.sigma_rad, off.sigma_rad);
  EXPECT_EQ(on.variance_m, off.variance_m);
}

TEST(Reach, ApproachFromBelowTheHorizontalIsLimited) {
  // The front face's 8 x 6 cm rectangle turned to face a C-shape whose z_G = -n points 45 deg
  // up, i.e. the gripper comes from below the table's horizontal; in the C frame it is the same
  // rectangle, so Steps 5-7 accept it as before.
  const Eigen::Vector3f P(0.0f, 0.02f, 0.48f), X(1, 0, 0);
  const Eigen::Vector3f n = Eigen::Vector3f(0.0f, 1.0f, -1.0f).normalized();
  const Eigen::Vector3f V = n.cross(X);
  std::vector<Eigen::Vector3f> face;
  for (int i = -20; i <= 20; ++i)
    for (int j = -15; j <= 15; ++j) face.push_back(P + 0.002f * float(i) * X + 0.002f * float(j) * V);
  const Eigen::Vector4d table = table_below_camera(0.05);
  Model model = lacquey_model(false);
  model.config.reach_table_check = false;
  model.config.reach_max_approach_elevation_rad = M_PI / 2;
  const Candidate free = evaluate(model, face, {}, table, P, n, X);
  EXPECT_EQ(free.reject, Reject::none);
  EXPECT_NEAR(free.approach_elevation_rad, M_PI / 4, 1e-6);
  model.config.reach_max_approach_elevation_rad = 0.5;  // < 45 deg
  EXPECT_EQ(evaluate(model, face, {}, table, P, n, X).reject, Reject::approach_angle);
  model.config.reach_max_approach_elevation_rad = 0.0;  // never from below the horizontal
  EXPECT_EQ(evaluate(model, face, {}, table, P, n, X).reject, Reject::approach_angle);
}

// ---- Palm and sweep vs the object ------------------------------------------------------------

TEST(Reach, PalmInsideTheObjectsPointsRejectsTheCandidate) {
  // Palm box at the grasp pose: |x| <= 4.5 cm, |y| <= 3.5 cm, 5.5-11.5 cm above the centre,
  // i.e. 1.5-7.5 cm above the top face. A patch of object points 5 cm above the top face at
  // x = 3.5 cm (outside the fingers' slab |x| <= 2 cm, so Steps 5-7 never see it).
  const TopDown t;
  std::vector<Eigen::Vector3f> with_part = t.points;
  for (int k = -5; k <= 5; ++k) with_part.push_back(t.beside(0.05, 0.002 * k));
  Model model = lacquey_model();
  model.config.reach_palm_check = false;
  model.config.reach_sweep_check = false;
  EXPECT_EQ(evaluate(model, with_part, {}, t.table, t.P, t.n, t.X).reject, Reject::none);
  model.config.reach_palm_check = true;
  EXPECT_EQ(evaluate(model, with_part, {}, t.table, t.P, t.n, t.X).reject, Reject::palm);
  // The same points as C_unseen (eq. 6) count too: the hidden object is solid.
  std::vector<Eigen::Vector3f> hidden;
  for (int k = -5; k <= 5; ++k) hidden.push_back(t.beside(0.05, 0.002 * k));
  EXPECT_EQ(evaluate(model, t.points, hidden, t.table, t.P, t.n, t.X).reject, Reject::palm);
  // Without a palm size (e.g. no gripper) the palm is not checked.
  Model no_palm = lacquey_model(false);
  EXPECT_EQ(evaluate(no_palm, with_part, {}, t.table, t.P, t.n, t.X).reject, Reject::none);
}

TEST(Reach, ObjectInThePalmsApproachPathRejectsOnlyWithTheSweep) {
  // 12 cm above the top face (16 cm above the centre): above the palm at the grasp pose (up to
  // 11.5 cm) but inside its path from the pre-grasp pose 8 cm further back (up to 19.5 cm).
  const TopDown t;
  std::vector<Eigen::Vector3f> with_part = t.points;
  for (int k = -5; k <= 5; ++k) with_part.push_back(t.beside(0.12, 0.002 * k));
  Model model = lacquey_model();
  model.config.reach_sweep_check = false;
  EXPECT_EQ(evaluate(model, with_part, {}, t.table, t.P, t.n, t.X).reject, Reject::none);
  model.config.reach_sweep_check = true;
  EXPECT_EQ(evaluate(model, with_part, {}, t.table, t.P, t.n, t.X).reject, Reject::sweep);
  model.config.reach_pregrasp_offset_m = 0.03;  // a shorter approach starts below the part
  EXPECT_EQ(evaluate(model, with_part, {}, t.table, t.P, t.n, t.X).reject, Reject::none);
}

// ---- Whole synthesis: a rendered cylinder standing on a table ----------------------------------

struct StandingCylinder {
  PointCloud cloud;
  Eigen::Vector4d table;
  graspbench::GripperModel gripper;
  StandingCylinder() {
    const auto shapes = synthetic::upright_cylinder(0.03, 0.20, 0.55);
    cloud = synthetic::render(shapes);
    const Eigen::Isometry3d& T = shapes[0].T_camera_shape;  // local z up, centred
    const Eigen::Vector3d up = T.linear().col(2);
    const Eigen::Vector3d base = T.translation() - 0.10 * up;
    table << up, -up.dot(base);  // n towards the camera (the camera looks down at the table)
    gripper = synthetic::test_gripper();
    gripper.palm_size_m = Eigen::Vector3d(0.09, 0.07, 0.06);
    gripper.palm_offset_m = 0.055;
  }
  GraspResult run(const CShapeConfig& config) const {
    Model model;
    model.config = config;
    EXPECT_EQ(resolve_dims(config, &gripper, &model.dims), "");
    Workspace ws;
    GraspRequest req;
    req.object_cloud_camera = &cloud;
    req.gripper = &gripper;
    req.table_plane_camera = table;
    graspbench::Rng rng(7);
    return synthesize(model, ws, req, rng);
  }
};

/// Lowest signed distance above `table` of the gripper of grasp `g` at its grasp and pre-grasp
/// poses, from sampled points (independent of the closed form): C_c's outer circle and tips at
/// both ends of the finger width, cut where the real fingers end, and the palm box's corners.
double sampled_lowest(const graspbench::Grasp& g, const Eigen::Vector4d& table, const Model& model,
                      double pre_m) {
  const CShapeDims& d = model.dims;
  std::vector<Eigen::Vector3d> body_G;
  for (double x : {-0.5 * d.width_m, 0.5 * d.width_m}) {
    for (int k = 0; k < 720; ++k) {  // C_c's outer circle, in the C frame (x, y, z)
      const double a = 2 * M_PI * k / 720.0;
      const double y = d.r2_m * std::cos(a), z = d.r2_m * std::sin(a);
      if (!in_cshape(d.r1_m, d.r2_m, 0.5 * d.width_m, x, 0.999 * y, 0.999 * z)) continue;
      // The real fingers end finger_tip_m beyond the grasp centre (CShapeDims::finger_tip_m),
      // before C_c's tips at -sqrt(r2^2 - r1^2): nothing of the gripper is below that.
      if (d.finger_tip_m > 0.0 && z < -d.finger_tip_m) continue;
      body_G.emplace_back(-x, y, -z);  // G: x_G = -X_c, y_G = Y_c, z_G = -Z_c
    }
  }
  const Eigen::Vector3d h = 0.5 * d.palm_size_m;
  for (int i = 0; i < 8; ++i)
    body_G.emplace_back((i & 1 ? 1 : -1) * h.x(), (i & 2 ? 1 : -1) * h.y(),
                        i & 4 ? -d.palm_offset_m : -d.palm_offset_m - d.palm_size_m.z());
  double lowest = std::numeric_limits<double>::infinity();
  for (double s : {0.0, pre_m})
    for (const auto& q : body_G) {
      const Eigen::Vector3d p = g.T_world_grasp * (q - Eigen::Vector3d(0, 0, s));
      lowest = std::min(lowest, table.head<3>().dot(p) + table[3]);
    }
  return lowest;
}

TEST(Reach, EveryGraspOfAStandingCylinderClearsTheTableAndCountsAddUp) {
  const StandingCylinder sc;
  CShapeConfig config;
  config.mode = Mode::all;
  config.reach_stop_at_table = false;  // the checks after Step 7 alone (the stop: LowBox test)
  const GraspResult on = sc.run(config);
  CShapeConfig paper = config;
  paper.reach_table_check = paper.reach_palm_check = paper.reach_sweep_check = false;
  paper.reach_max_approach_elevation_rad = M_PI / 2;
  const GraspResult off = sc.run(paper);
  ASSERT_FALSE(on.grasps.empty()) << on.message;
  Model model;
  ASSERT_EQ(resolve_dims(config, &sc.gripper, &model.dims), "");
  for (const auto& g : on.grasps)
    EXPECT_GE(sampled_lowest(g, sc.table, model, config.reach_pregrasp_offset_m),
              config.reach_table_clearance_m - 1e-4);
  // The check is not vacuous here: the paper alone proposes grasps that hit the table.
  int through = 0;
  for (const auto& g : off.grasps)
    through += sampled_lowest(g, sc.table, model, config.reach_pregrasp_offset_m) < 0.0;
  EXPECT_GT(through, 0);
  // The extension runs after Step 7 and only removes the paper's survivors.
  const auto& v = on.diagnostics.values;
  const auto& w = off.diagnostics.values;
  for (const char* key : {"candidates", "rejected_collision", "rejected_no_contact", "rejected_geometry"})
    EXPECT_EQ(v.at(key), w.at(key)) << key;
  EXPECT_EQ(w.at("valid_grasps"), v.at("valid_grasps") + v.at("rejected_table") +
                                      v.at("rejected_approach_angle") + v.at("rejected_palm") +
                                      v.at("rejected_sweep"));
  EXPECT_GT(v.at("rejected_table"), 0.0);
  EXPECT_EQ(v.at("reach_table_plane_known"), 1.0);
  EXPECT_EQ(v.at("reach_palm_known"), 1.0);
  bool timed = false;
  for (const auto& [name, s] : on.diagnostics.step_times_s) timed |= name == "ext_reach";
  EXPECT_TRUE(timed);
}

TEST(Reach, ACShapeOverALowBoxStopsAtTheTableInsteadOfBeingRejected) {
  // An 8 x 8 x 3 cm box on the table: coming down to the first contact (Step 5), C_c's tips
  // reach sqrt(r2^2 - r1^2) + r1 = 11.2 cm below the top, 8.2 cm into the table, so every
  // top-down C-shape fails the table check; stopped at the clearance, they hold the box between
  // the fingertips.
  StandingCylinder sc;  // for its gripper
  const auto shapes = synthetic::standing_box(Eigen::Vector3d(0.08, 0.08, 0.03), 0.3, 0.55);
  sc.cloud = synthetic::render(shapes);
  const Eigen::Isometry3d& T = shapes[0].T_camera_shape;
  const Eigen::Vector3d up = T.linear().col(2);
  const Eigen::Vector3d base = T.translation() - 0.015 * up;
  sc.table << up, -up.dot(base);
  CShapeConfig config;
  config.mode = Mode::all;
  config.reach_stop_at_table = false;
  const GraspResult stopped_never = sc.run(config);
  EXPECT_TRUE(stopped_never.grasps.empty());
  config.reach_stop_at_table = true;
  const GraspResult r = sc.run(config);
  ASSERT_FALSE(r.grasps.empty()) << r.message;
  Model model;
  ASSERT_EQ(resolve_dims(config, &sc.gripper, &model.dims), "");
  for (const auto& g : r.grasps) {
    EXPECT_GE(sampled_lowest(g, sc.table, model, config.reach_pregrasp_offset_m),
              config.reach_table_clearance_m - 1e-4);
    EXPECT_GT(g.metrics.at("table_raise_m"), 0.0);
    EXPECT_LE(g.metrics.at("table_raise_m"), model.dims.r2_m);
  }
}

}  // namespace
}  // namespace cshape
