#include "bullet_checker.hpp"
#include "test_support.hpp"

#include <graspbench/error.hpp>
#include <graspbench/primitives.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>

#include <sys/wait.h>
#include <unistd.h>

namespace graspbench::bullet_check {
namespace {

namespace t = testing;

Eigen::Isometry3d at(const Eigen::Vector3d& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = p;
  return T;
}

/// A 5 cm, 100 g box resting on the table at the origin.
Scene box_scene(double mass_kg = 0.1, double friction = 0.8) {
  return t::table_scene(make_object("box5", make_box_mesh(Eigen::Vector3d::Constant(0.05)), mass_kg, friction),
                        at({0, 0, 0.025}));
}

/// box_scene with a 2 x 2 x 1 cm slab centred 12.5 cm above the table, over the box: in a
/// top-down approach to the box the palm passes through it.
Scene box_scene_with_slab() {
  Scene scene = box_scene();
  Obstacle slab;
  slab.name = "slab";
  slab.box_size_m = Eigen::Vector3d(0.02, 0.02, 0.01);
  slab.T_world_obstacle = at({0, 0, 0.125});
  scene.obstacles.push_back(slab);
  return scene;
}

using testing::check;

std::string describe(const CheckResult& r) {
  std::string s = std::string(to_string(r.status)) + " " + to_string(r.outcome) + " slip " + std::to_string(r.slip_m) +
                  " contacts " + std::to_string(r.contact_count) + " " + r.message;
  for (const auto& [k, v] : r.diagnostics.values) s += " " + k + "=" + std::to_string(v);
  return s;
}

TEST(BulletCheckParams, DefaultsMatchTheConfigStruct) {
  const CheckConfig c = config_from_params(default_params(param_specs()));
  const CheckConfig d;
  EXPECT_EQ(c.time_step_s, d.time_step_s);
  EXPECT_EQ(c.solver_iterations, d.solver_iterations);
  EXPECT_EQ(c.lift_height_m, 0.15);
  EXPECT_EQ(c.shake_directions_grasp, d.shake_directions_grasp);
  EXPECT_EQ(c.decomposition.cells_per_longest_axis, d.decomposition.cells_per_longest_axis);
  for (const auto& spec : param_specs()) EXPECT_EQ(check_param_value(spec, spec.default_value), "") << spec.name;
}

TEST(BulletCheckParams, ShakeDirectionsMustBeTriplets) {
  ParamSet p = default_params(param_specs());
  p.set("shake_directions_grasp", std::vector<double>{0, 0, 1, 1});
  EXPECT_THROW(config_from_params(p), Error);
  p.set("shake_directions_grasp", std::vector<double>{0, 0, 0});
  EXPECT_THROW(config_from_params(p), Error);
}

TEST(BulletCheck, MissingInputsAreInvalidInput) {
  const Scene scene = box_scene();
  const Grasp grasp = t::top_down_grasp({0, 0, 0.025});
  const GripperModel gripper = t::parallel_jaw();
  Rng rng(1);
  CheckRequest r;
  r.grasp = &grasp;
  r.gripper = &gripper;
  CheckResult res = run_check(CheckConfig{}, r, rng);
  EXPECT_EQ(res.status, Status::invalid_input);
  EXPECT_NE(res.message.find("scene"), std::string::npos) << res.message;

  r.scene = &scene;
  r.grasp = nullptr;
  res = run_check(CheckConfig{}, r, rng);
  EXPECT_EQ(res.status, Status::invalid_input);
  EXPECT_NE(res.message.find("grasp"), std::string::npos) << res.message;

  r.grasp = &grasp;
  r.gripper = nullptr;
  res = run_check(CheckConfig{}, r, rng);
  EXPECT_EQ(res.status, Status::invalid_input);
  EXPECT_NE(res.message.find("gripper"), std::string::npos) << res.message;

  r.gripper = &gripper;
  r.object_index = 1;
  res = run_check(CheckConfig{}, r, rng);
  EXPECT_EQ(res.status, Status::invalid_input);
  EXPECT_NE(res.message.find("object_index 1"), std::string::npos) << res.message;

  GripperModel bad = gripper;
  bad.max_opening_m = 0;
  r.object_index = 0;
  r.gripper = &bad;
  res = run_check(CheckConfig{}, r, rng);
  EXPECT_EQ(res.status, Status::invalid_input);
  EXPECT_NE(res.message.find("max_opening_m"), std::string::npos) << res.message;
}

TEST(BulletCheck, ParallelJawCentredOnBoxSucceeds) {
  const CheckResult r = check(box_scene(), t::top_down_grasp({0, 0, 0.025}), t::parallel_jaw());
  ASSERT_EQ(r.status, Status::ok) << r.message;
  EXPECT_EQ(r.outcome, CheckOutcome::success) << describe(r);
  EXPECT_GT(r.contact_count, 0);
  EXPECT_LT(r.slip_m, 0.005) << describe(r);
  // The object went up with the gripper.
  EXPECT_GT(r.diagnostics.values.at("object_lift_m"), 0.13) << describe(r);
  std::vector<std::string> phases;
  for (const auto& [name, s] : r.diagnostics.step_times_s) phases.push_back(name);
  EXPECT_EQ(phases, (std::vector<std::string>{"setup", "settle", "approach", "close", "lift", "shake", "hold"}));
}

TEST(BulletCheck, GraspBesideTheObjectHasNoContact) {
  const CheckResult r = check(box_scene(), t::top_down_grasp({0.10, 0, 0.025}), t::parallel_jaw());
  ASSERT_EQ(r.status, Status::ok) << r.message;
  EXPECT_EQ(r.outcome, CheckOutcome::no_contact) << describe(r);
  EXPECT_EQ(r.contact_count, 0);
}

TEST(BulletCheck, PadEdgeThatDeflectsALightSphereOutOfItsPathPushesIt) {
  // A 20 g ball (radius 15 mm, mu 0.2) whose centre lies 4 mm outside the pads' band
  // (|x| <= w/2): each closing pad meets it with its edge, where the contact normal leans
  // 4 mm / 14.5 mm = 0.28 towards +x, more than mu = 0.2 can hold, so the ball is squeezed out
  // of the band. To leave it, its centre must move at least 15 - 4 = 11 mm: the fingers moved
  // the object by more than 1 cm and close on nothing: pushed.
  const GripperModel g = t::parallel_jaw();
  const double r_ball = 0.015, x = 0.5 * g.width_m + 0.004;
  const Scene scene = t::table_scene(make_object("ball", make_sphere_mesh(r_ball, 12, 24), 0.02, 0.2),
                                     Eigen::Isometry3d(Eigen::Translation3d(x, 0, r_ball)));
  // Pad tips 3 mm above the table (the test gripper's pads reach 15 mm beyond the grasp centre).
  const CheckResult r = check(scene, t::top_down_grasp({0, 0, 0.018}), g);
  ASSERT_EQ(r.status, Status::ok) << r.message;
  EXPECT_EQ(r.outcome, CheckOutcome::pushed) << describe(r);
  EXPECT_GT(r.diagnostics.values.at("push_m"), 0.01) << describe(r);
}

TEST(BulletCheck, GraspThroughTheTableCollidesOnTheApproach) {
  const CheckResult r = check(box_scene(), t::top_down_grasp({0.15, 0, 0.0}), t::parallel_jaw());
  ASSERT_EQ(r.status, Status::ok) << r.message;
  EXPECT_EQ(r.outcome, CheckOutcome::approach_collision) << describe(r);
  EXPECT_EQ(r.diagnostics.values.at("approach_collision_palm"), 0.0);  // a pad
  EXPECT_EQ(r.diagnostics.values.at("approach_collision_object"), 0.0);  // the table
  // It stopped where the pad tips (15 mm ahead of the grasp centre) met the table top.
  const double stop_m = r.diagnostics.values.at("approach_collision_at_m");
  EXPECT_GT(stop_m, 0.08 - 0.015 - 0.005);
  EXPECT_LT(stop_m, 0.08 - 0.015 + 0.003);
}

TEST(BulletCheck, GraspThroughTheObjectCollidesOnTheApproach) {
  // Pads 15 mm wider than the box would fit; a 3 cm opening cannot pass around a 5 cm box.
  Grasp g = t::top_down_grasp({0, 0, 0.025});
  g.opening_width_m = 0.03;
  const CheckResult r = check(box_scene(), g, t::parallel_jaw());
  ASSERT_EQ(r.status, Status::ok) << r.message;
  EXPECT_EQ(r.outcome, CheckOutcome::approach_collision) << describe(r);
  EXPECT_EQ(r.diagnostics.values.at("approach_collision_object"), 1.0);
  // The pads' swept volumes overlap the box: simulated, not skipped.
  EXPECT_EQ(r.diagnostics.values.at("approach_skipped"), 0.0);
  EXPECT_LE(r.diagnostics.values.at("approach_clearance_m"), 0.0);
}

// ---- The approach is skipped only when the volume the gripper sweeps clears everything.

TEST(BulletCheckApproachSkip, ClearCentredGraspIsSkippedAndStillHolds) {
  // The test jaw centred on the 5 cm box: at the grasp the palm face is 35 mm above the box
  // centre, 10 mm above its top, less the box hull's 1 mm margin: 9 mm, the nearest the swept
  // gripper comes to anything (pad tips end 10 mm above the table, open pads pass 17.5 mm from
  // the sides, less the margin). 9 mm > 3 mm: nothing to simulate.
  const CheckResult r = check(box_scene(), t::top_down_grasp({0, 0, 0.025}), t::parallel_jaw());
  ASSERT_EQ(r.status, Status::ok) << r.message;
  const auto& v = r.diagnostics.values;
  EXPECT_EQ(v.at("approach_skipped"), 1.0) << describe(r);
  EXPECT_NEAR(v.at("approach_clearance_m"), 0.009, 3e-4) << describe(r);
  EXPECT_EQ(v.count("approach_steps"), 0u) << describe(r);
  EXPECT_EQ(r.outcome, CheckOutcome::success) << describe(r);
  EXPECT_LT(r.slip_m, 0.005) << describe(r);
  EXPECT_GT(v.at("object_lift_m"), 0.13) << describe(r);
}

/// The physics of a check: its diagnostics less the approach's bookkeeping (what was skipped,
/// how many steps, contact points and table tests it took, the per-step means over all steps).
std::map<std::string, double> physics_of(const CheckResult& r) {
  auto v = r.diagnostics.values;
  for (const char* k : {"approach_clearance_m", "approach_required_clearance_m", "approach_skipped_m", "approach_steps_saved", "approach_prefix_tests",
                        "approach_steps", "approach_contact_points", "steps", "simulated_s", "contact_points_per_step",
                        "manifolds_per_step", "hidden_points_per_step", "table_half_space_tests", "table_box_tests"}) {
    v.erase(k);
  }
  return v;
}

void expect_same_physics(const CheckResult& a, const CheckResult& b, double tol_m) {
  EXPECT_EQ(a.outcome, b.outcome) << describe(a) << "\n" << describe(b);
  EXPECT_NEAR(a.slip_m, b.slip_m, tol_m);
  const auto pa = physics_of(a), pb = physics_of(b);
  ASSERT_EQ(pa.size(), pb.size()) << describe(a) << "\n" << describe(b);
  for (const auto& [k, v] : pa) {
    ASSERT_EQ(pb.count(k), 1u) << k;
    // Counts of steps and points within one (a step of the approach's transient), lengths
    // within tol_m.
    EXPECT_NEAR(v, pb.at(k), std::max(1.0, 1e-3 * std::abs(v)) * (k.find("_m") == std::string::npos ? 1.0 : tol_m)) << k;
  }
}

CheckConfig never_skip() {
  CheckConfig c;
  c.approach_skip_clearance_m = 0.0;
  return c;
}

TEST(BulletCheckApproachSkip, PadPathWithinTheMarginIsSimulatedAfterItsClearPrefix) {
  // Grasp centre 14.5 mm off the box centre along the closing axis: the -y pad's inner face
  // (42.5 mm from the centre) passes 42.5 - 14.5 - 25 = 3 mm from the box side, 2 mm from its
  // 1 mm margin: inside the 3 mm skip margin, so the approach is simulated from where the pad
  // comes within 3 mm of the box's top edge, as with the skip disabled. Its tips start
  // 80 - 15 = 65 mm above the grasp centre, 40 mm above the box top, 39 mm above its margin, and
  // stay 3 mm from the edge while sqrt(h^2 + (2 mm)^2) >= 3 mm: a clear prefix of
  // 39 - sqrt(5) = 36.76 mm. The box still fits between the open pads, so it is held
  // (2 x 0.8 x 40 N of friction against 1 N of weight plus a one-weight tug).
  const Grasp grasp = t::top_down_grasp({0, 0.0145, 0.025});
  const CheckResult r = check(box_scene(), grasp, t::parallel_jaw());
  ASSERT_EQ(r.status, Status::ok) << r.message;
  const auto& v = r.diagnostics.values;
  EXPECT_EQ(v.at("approach_skipped"), 0.0) << describe(r);
  EXPECT_NEAR(v.at("approach_clearance_m"), 0.002, 3e-4) << describe(r);
  const double step_m = CheckConfig{}.time_step_s * CheckConfig{}.approach_speed_mps;
  const double s_star = 0.039 - std::sqrt(5.0) * 1e-3;
  EXPECT_LE(v.at("approach_skipped_m"), s_star + 1e-5) << describe(r);
  EXPECT_GE(v.at("approach_skipped_m"), s_star - 1.5 * step_m) << describe(r);
  EXPECT_GT(v.at("approach_steps"), 0.0) << describe(r);
  EXPECT_EQ(v.at("approach_steps") + v.at("approach_steps_saved"),
            std::ceil(0.08 / step_m - 1e-9) + std::ceil(0.05 / CheckConfig{}.time_step_s - 1e-9));
  EXPECT_EQ(r.outcome, CheckOutcome::success) << describe(r);

  const CheckResult s = check(box_scene(), grasp, t::parallel_jaw(), never_skip());
  ASSERT_EQ(s.status, Status::ok) << s.message;
  EXPECT_EQ(s.diagnostics.values.at("approach_skipped"), 0.0);
  EXPECT_EQ(s.diagnostics.values.at("approach_steps_saved"), 0.0);
  EXPECT_EQ(s.diagnostics.values.count("approach_clearance_m"), 0u);
  // The object creeps by micrometres at rest, for fewer steps here, and a grasp grows such
  // differences: lengths within 1 mm, a tenth of the 1 cm slip and push thresholds.
  expect_same_physics(r, s, 1e-3);
}

TEST(BulletCheckApproachSkip, ClearPrefixPutsTheGripperWhereTheSimulationHasIt) {
  // After the skipped prefix, each simulated approach step has every gripper link where the
  // fully simulated approach has it at that step: the multibody (its palm servo's start-up lag,
  // 0.7^k of a step, gone) and the rigid hand (kinematic palm on its path, phalanges integrated
  // one step ahead of it).
  const Grasp grasp = t::top_down_grasp({0, 0.0145, 0.025});
  for (const GripperModel& gripper : {t::parallel_jaw(), t::underactuated()}) {
    std::vector<std::vector<Eigen::Vector3d>> links_m[2];  // per approach frame, per link
    int saved = 0;
    for (int run = 0; run < 2; ++run) {
      const auto file = std::filesystem::temp_directory_path() / ("bullet_check_prefix_" + std::to_string(run) + ".jsonl");
      const Scene scene = box_scene();
      CheckRequest request;
      request.scene = &scene;
      request.grasp = &grasp;
      request.gripper = &gripper;
      request.trace_file = file;
      CheckConfig c = run == 0 ? CheckConfig{} : never_skip();
      c.trace_stride = 1;
      Rng rng(1);
      const CheckResult r = run_check(c, request, rng);
      ASSERT_EQ(r.status, Status::ok) << r.message;
      if (run == 0) saved = static_cast<int>(r.diagnostics.values.at("approach_steps_saved"));
      std::ifstream in(file);
      std::string line;
      std::getline(in, line);  // header
      while (std::getline(in, line)) {
        const auto frame = nlohmann::json::parse(line);
        if (frame.at("phase") != "approach") continue;
        links_m[run].emplace_back();
        for (const auto& l : frame.at("links")) {
          const auto& p = l.at("position_m");
          links_m[run].back().emplace_back(p.at(0).get<double>(), p.at(1).get<double>(), p.at(2).get<double>());
        }
      }
    }
    EXPECT_GT(saved, 10) << gripper.name;
    ASSERT_GT(links_m[0].size(), 0u);
    // The full run's step saved + 1 + i is the skipping run's first simulated step + i.
    for (std::size_t i = 0; i < links_m[0].size() && saved + i < links_m[1].size(); ++i) {
      for (std::size_t l = 0; l < links_m[0][i].size(); ++l) {
        EXPECT_LT((links_m[0][i][l] - links_m[1][saved + i][l]).norm(), 5e-6)
            << gripper.name << " approach step " << saved + 1 + i << " link " << l;
      }
    }
  }
}

TEST(BulletCheckApproachSkip, ApproachCollisionsStayAtTheSameTravel) {
  // Pads through the table (tips 15 mm ahead of the grasp centre, on the table top), and the
  // palm through a slab over the box: the prefix is skipped, and the contact comes at the
  // travel where the fully simulated approach meets it, within one step.
  const Scene slab_scene = box_scene_with_slab();
  const double step_m = CheckConfig{}.time_step_s * CheckConfig{}.approach_speed_mps;
  struct Case {
    Scene scene;
    Grasp grasp;
  };
  const std::vector<Case> cases = {{box_scene(), t::top_down_grasp({0.15, 0, 0.0})},
                                   {slab_scene, t::top_down_grasp({0, 0, 0.025})}};
  for (const GripperModel& gripper : {t::parallel_jaw(), t::underactuated()}) {
    for (const auto& c : cases) {
      const CheckResult r = check(c.scene, c.grasp, gripper);
      const CheckResult s = check(c.scene, c.grasp, gripper, never_skip());
      ASSERT_EQ(r.status, Status::ok) << r.message;
      EXPECT_EQ(s.outcome, CheckOutcome::approach_collision) << gripper.name << " " << describe(s);
      EXPECT_EQ(r.outcome, s.outcome) << gripper.name << " " << describe(r);
      EXPECT_GT(r.diagnostics.values.at("approach_steps_saved"), 0.0) << gripper.name << " " << describe(r);
      EXPECT_NEAR(r.diagnostics.values.at("approach_collision_at_m"), s.diagnostics.values.at("approach_collision_at_m"),
                  step_m * 1.001)
          << gripper.name;
      EXPECT_EQ(r.diagnostics.values.at("approach_collision_palm"), s.diagnostics.values.at("approach_collision_palm"));
      EXPECT_EQ(r.diagnostics.values.at("approach_collision_object"),
                s.diagnostics.values.at("approach_collision_object"));
    }
  }
}

TEST(BulletCheckApproachSkip, ObstacleInTheMiddleOfThePathStillCollides) {
  // A 1 cm slab at z in [12, 13] cm over the box, inside the palm's footprint and between the
  // pads' paths: 10 mm below the palm (face at 14 cm) at the pre-grasp pose and 10 mm above it
  // (top at 11 cm) at the grasp, so both ends are clear; the palm passes through it on the way.
  const Scene scene = box_scene_with_slab();
  const CheckResult r = check(scene, t::top_down_grasp({0, 0, 0.025}), t::parallel_jaw());
  ASSERT_EQ(r.status, Status::ok) << r.message;
  EXPECT_EQ(r.diagnostics.values.at("approach_skipped"), 0.0) << describe(r);
  EXPECT_LE(r.diagnostics.values.at("approach_clearance_m"), 0.0) << describe(r);
  EXPECT_EQ(r.outcome, CheckOutcome::approach_collision) << describe(r);
  EXPECT_EQ(r.diagnostics.values.at("approach_collision_palm"), 1.0) << describe(r);
  EXPECT_EQ(r.diagnostics.values.at("approach_collision_object"), 0.0) << describe(r);
  // The palm face met the slab's top after 14 - 13 = 1 cm of travel.
  EXPECT_NEAR(r.diagnostics.values.at("approach_collision_at_m"), 0.01, 0.002) << describe(r);
}

TEST(BulletCheck, HeavySlipperyObjectInAWeakGripIsLost) {
  // 2 kg at friction 0.1 needs 98 N of squeeze per finger to hold; the grip gives 5 N.
  const CheckResult r = check(box_scene(2.0, 0.1), t::top_down_grasp({0, 0, 0.025}), t::parallel_jaw(5.0));
  ASSERT_EQ(r.status, Status::ok) << r.message;
  EXPECT_TRUE(r.outcome == CheckOutcome::slipped || r.outcome == CheckOutcome::dropped) << describe(r);
}

TEST(BulletCheck, UnderactuatedCShapeAroundThinCylinderSucceeds) {
  // Upright cylinder of radius 2 cm (opening 2 r1 = 9 cm), grasped from the side at mid-height.
  const Scene scene = t::table_scene(
      make_object("can", make_cylinder_mesh(0.02, 0.15, 32), 0.2, 0.8), at({0, 0, 0.075}));
  const CheckResult r = check(scene, t::side_grasp({0, 0, 0.08}), t::underactuated());
  ASSERT_EQ(r.status, Status::ok) << r.message;
  EXPECT_EQ(r.outcome, CheckOutcome::success) << describe(r);
  EXPECT_GT(r.contact_count, 0);
}

/// The 5 cm, 100 g box as four 11.75 mm layers 1 mm apart (each piece's 1 mm margin closes the
/// gaps): one rigid body of four convex pieces, so each pad presses on up to four pieces at once.
Scene layered_box_scene() {
  ObjectModel box = make_object("layered_box5", make_box_mesh(Eigen::Vector3d::Constant(0.05)), 0.1, 0.8);
  const double layer_m = (0.05 - 3 * 0.001) / 4;
  for (int k = 0; k < 4; ++k) {
    const double z0 = -0.025 + k * (layer_m + 0.001);
    std::vector<Eigen::Vector3d> piece;
    for (double x : {-0.025, 0.025}) {
      for (double y : {-0.025, 0.025}) {
        for (double z : {z0, z0 + layer_m}) piece.emplace_back(x, y, z);
      }
    }
    box.convex_pieces_object.push_back(piece);
  }
  return t::table_scene(box, at({0, 0, 0.025}));
}

TEST(BulletCheck, PadPressingOnSeveralPiecesHoldsLikeOnOne) {
  // Each pad's face meets the side faces of several layers, all with one normal: the solver gets
  // only the patch's extreme points. The box is as rigid as the one-piece box, so it must be held
  // as firmly: 2 x 0.8 x 40 N of friction against 1 N of weight plus a one-weight tug.
  const CheckResult r = check(layered_box_scene(), t::top_down_grasp({0, 0, 0.025}), t::parallel_jaw());
  ASSERT_EQ(r.status, Status::ok) << r.message;
  EXPECT_EQ(r.diagnostics.values.at("convex_pieces"), 4.0) << describe(r);
  EXPECT_GT(r.diagnostics.values.at("hidden_points_per_step"), 1.0) << describe(r);
  EXPECT_EQ(r.outcome, CheckOutcome::success) << describe(r);
  EXPECT_LT(r.slip_m, 0.005) << describe(r);
  EXPECT_GT(r.diagnostics.values.at("object_lift_m"), 0.13) << describe(r);
}

TEST(BulletCheck, SameInputsAndSeedGiveTheSameResultBitForBit) {
  CheckConfig config;
  config.position_noise_m = 0.003;
  config.angle_noise_rad = 0.05;
  const Scene scene = box_scene();
  const Grasp grasp = t::top_down_grasp({0, 0, 0.025});
  const CheckResult a = check(scene, grasp, t::parallel_jaw(), config, 7);
  const CheckResult b = check(scene, grasp, t::parallel_jaw(), config, 7);
  ASSERT_EQ(a.status, Status::ok) << a.message;
  EXPECT_EQ(a.outcome, b.outcome);
  EXPECT_EQ(std::memcmp(&a.slip_m, &b.slip_m, sizeof(double)), 0) << a.slip_m << " vs " << b.slip_m;
  EXPECT_EQ(a.contact_count, b.contact_count);
  EXPECT_EQ(a.diagnostics.values, b.diagnostics.values);
  // Another seed perturbs the grasp differently, so the motion differs.
  const CheckResult c = check(scene, grasp, t::parallel_jaw(), config, 8);
  EXPECT_NE(a.slip_m, c.slip_m);
}

TEST(BulletCheck, CentredBoxGraspHoldsUnderPoseNoise) {
  // Robustness trials: 3 mm / 3 deg of grasp noise leave a 5 cm box well inside an 8.5 cm jaw.
  CheckConfig config;
  config.position_noise_m = 0.003;
  config.angle_noise_rad = 0.05;
  const Scene scene = box_scene();
  const Grasp grasp = t::top_down_grasp({0, 0, 0.025});
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const CheckResult r = check(scene, grasp, t::parallel_jaw(), config, seed);
    ASSERT_EQ(r.status, Status::ok) << r.message;
    EXPECT_EQ(r.outcome, CheckOutcome::success) << "seed " << seed << ": " << describe(r);
  }
}

TEST(BulletCheck, ForkedChildGivesTheSameBitsAsTheParent) {
  // The runner checks in forked workers: no thread may be left running, and a check in a child
  // (with the caches inherited warm) must equal the parent's bit for bit.
  const Scene scene = t::table_scene(
      make_object("cup", t::cup_mesh(0.035, 0.005, 0.1, 0.008, 32, 4), 0.25, 0.8), at({0, 0, 0}));
  const Grasp grasp = t::top_down_grasp({0, 0, 0.07});
  const CheckResult parent = check(scene, grasp, t::parallel_jaw());
  ASSERT_EQ(parent.status, Status::ok) << parent.message;
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const CheckResult child = check(scene, grasp, t::parallel_jaw());
    const double out[2] = {child.slip_m, static_cast<double>(child.contact_count)};
    const bool ok = write(fds[1], out, sizeof out) == static_cast<ssize_t>(sizeof out);
    _exit(ok && child.outcome == parent.outcome ? 0 : 1);
  }
  close(fds[1]);
  double got[2] = {-1, -1};
  const ssize_t n = read(fds[0], got, sizeof got);
  close(fds[0]);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_EQ(n, static_cast<ssize_t>(sizeof got));
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "child outcome differs from " << parent.outcome;
  EXPECT_EQ(std::memcmp(&got[0], &parent.slip_m, sizeof(double)), 0) << got[0] << " vs " << parent.slip_m;
  EXPECT_EQ(got[1], parent.contact_count);
}

TEST(BulletCheck, TraceFileHasHeaderAndOneLinePerStride) {
  const auto file = std::filesystem::temp_directory_path() / "bullet_check_trace_test.jsonl";
  std::filesystem::remove(file);
  const Scene scene = box_scene();
  const Grasp grasp = t::top_down_grasp({0.10, 0, 0.025});  // no_contact: short run
  const GripperModel gripper = t::parallel_jaw();
  const CheckResult r = check(scene, grasp, gripper, CheckConfig{}, 1, file);
  ASSERT_EQ(r.status, Status::ok) << r.message;
  std::ifstream in(file);
  std::string header, line;
  ASSERT_TRUE(std::getline(in, header));
  EXPECT_NE(header.find("\"format\":\"graspbench.physics_trace\""), std::string::npos) << header;
  int frames = 0;
  std::string last;
  while (std::getline(in, line)) {
    ++frames;
    last = line;
  }
  const int steps = static_cast<int>(r.diagnostics.values.at("steps"));
  EXPECT_EQ(frames, 1 + steps / CheckConfig{}.trace_stride);  // + the initial state
  EXPECT_NE(last.find("\"phase\":\"close\""), std::string::npos) << last;
  // palm + two pads
  std::size_t poses = 0;
  for (std::size_t p = last.find("\"position_m\":"); p != std::string::npos; p = last.find("\"position_m\":", p + 1))
    ++poses;
  EXPECT_EQ(poses, 1u + 3u);  // the object, the palm and two pads
  EXPECT_EQ(last.find("nan"), std::string::npos) << last;  // non-finite numbers are null
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace graspbench::bullet_check
