// The under-actuated hand in maximal coordinates (rigid_gripper.hpp): its statics against the
// declared tip force, and its joints within their stops under the whole protocol.
#include "bullet_checker.hpp"
#include "rigid_gripper.hpp"
#include "test_support.hpp"

#include <graspbench/gripper.hpp>
#include <graspbench/gripper_geometry.hpp>
#include <graspbench/json_io.hpp>
#include <graspbench/mesh.hpp>
#include <graspbench/primitives.hpp>
#include <graspbench/rng.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace graspbench::bullet_check {
namespace {

namespace t = testing;

GripperModel shipped_gripper(const std::string& name) {
  return load_gripper(std::string(GRASPBENCH_SOURCE_DIR "/configs/grippers/") + name + ".yaml");
}

/// A world without gravity holding the hand open at the origin (grasp frame = world) and, for
/// each finger, a static, frictionless 4 mm square bar along x 1 mm inside its inner face, its
/// top 1 mm below the fingertip: closing, each finger turns through the gap and presses the
/// bar's top edge with the face just below its tip. (Face clipping: a cylinder's GJK contact
/// came out 0.5 mm off on one side.)
struct TipBarRig {
  TipBarRig(const GripperModel& g, bool couple) {
    world.setGravity(btVector3(0, 0, 0));
    world.getSolverInfo().m_numIterations = CheckConfig{}.rigid_solver_iterations;
    world.getSolverInfo().m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;
    const CheckConfig c;
    RigidGripperSpec spec = rigid_gripper_spec(c);
    spec.distal_max_angle_rad = 0.0;  // distal locked straight: one link of length Lp + Ld
    spec.couple_fingers = couple;
    spec.group = 4;
    spec.mask = 1;
    auto dress = [](btCollisionObject& part, btPolyhedralConvexShape& shape, bool) {
      part.setFriction(1.0);
      shape.initializePolyhedralFeatures();
    };
    hand = std::make_unique<RigidGripper>(world, spec, g, Eigen::Isometry3d::Identity(), dress);
    const double tip_z = proximal_hinge_G(g, 0).z() + g.proximal_length_m + g.distal_length_m;
    lever_m = g.proximal_length_m + g.distal_length_m - kBarBelowTip_m + kBarHalf_m;  // the bar's top edge
    bar_shape = std::make_unique<btBoxShape>(btVector3(0.05f, btScalar(kBarHalf_m), btScalar(kBarHalf_m)));
    bar_shape->initializePolyhedralFeatures();
    bar_shape->setMargin(btScalar(c.collision_margin_m));
    for (int side = 0; side < 2; ++side) {
      const double s = side == 0 ? 1.0 : -1.0;
      const double inner_face_y = s * (proximal_hinge_G(g, side).y() * s - 0.5 * g.finger_thickness_m);
      const double y = inner_face_y - s * (0.001 + kBarHalf_m);
      btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, bar_shape.get());
      info.m_startWorldTransform.setOrigin(btVector3(0, btScalar(y), btScalar(tip_z - kBarBelowTip_m)));
      info.m_friction = 0.0;  // frictionless: a tangential force on the face, t/2 off the hinge axis, would add mu F t / 2 of torque
      bars[side] = std::make_unique<btRigidBody>(info);
      world.addRigidBody(bars[side].get(), 1, 4);
    }
  }
  ~TipBarRig() {
    hand.reset();
    for (auto& b : bars) world.removeRigidBody(b.get());
  }
  void step() {
    hand->before_step();
    world.stepSimulation(btScalar(CheckConfig{}.time_step_s), 0, btScalar(CheckConfig{}.time_step_s));
  }
  /// Normal force of the bar on side's distal phalanx over the last step [N].
  double bar_force_n(int side) const {
    double impulse = 0;
    const btCollisionObject* bar = bars[side].get();
    const btCollisionObject* distal = &hand->part(RigidGripper::kFirstFingerLink + 2 * side + 1);
    for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
      const btPersistentManifold* pm = dispatcher.getManifoldByIndexInternal(m);
      const bool pair = (pm->getBody0() == bar && pm->getBody1() == distal) ||
                        (pm->getBody1() == bar && pm->getBody0() == distal);
      for (int k = 0; pair && k < pm->getNumContacts(); ++k) impulse += pm->getContactPoint(k).getAppliedImpulse();
    }
    return impulse / CheckConfig{}.time_step_s;
  }

  static constexpr double kBarHalf_m = 0.002;          ///< half the bar's edge
  static constexpr double kBarBelowTip_m = 0.003;  ///< bar centre below the fingertip
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  std::unique_ptr<btBoxShape> bar_shape;
  std::unique_ptr<btRigidBody> bars[2];
  std::unique_ptr<RigidGripper> hand;
  double lever_m = 0;  ///< proximal hinge to the bar's contact edge along the finger [m]
};

// Statics of a finger pressing with its tip: the stalled proximal motor's torque limit
// F (Lp + Ld) balances the bar's normal force times its lever from the hinge, so the force is
// F (Lp + Ld) / lever: 1 % above the declared F for a contact 1 mm short of a 9-13 cm finger.
// Coupled (one actuator), the two fingers together press with twice that; how it splits between
// two fixed bars is statically indeterminate (a free object would move until the two are equal).
void expect_tip_force(const std::string& name, bool couple) {
  const GripperModel g = shipped_gripper(name);
  TipBarRig rig(g, couple);
  for (int i = 0; i < 5; ++i) rig.step();
  rig.hand->close();
  double force[2] = {0, 0};
  const int steps = 240, averaged = 24;  // 1 s of closing; the mean of its last 0.1 s
  for (int i = 0; i < steps; ++i) {
    rig.step();
    for (int side = 0; side < 2 && i >= steps - averaged; ++side) force[side] += rig.bar_force_n(side) / averaged;
  }
  const double expected_n = g.max_grip_force_n * (g.proximal_length_m + g.distal_length_m) / rig.lever_m;
  if (couple) {
    EXPECT_NEAR(force[0] + force[1], 2 * expected_n, 0.03 * 2 * expected_n) << name << " sides " << force[0] << ", " << force[1];
  }
  for (int side = 0; side < 2; ++side) {
    if (!couple) {
      EXPECT_NEAR(force[side], expected_n, 0.03 * expected_n) << name << " side " << side;
    }
    // Stalled on the bar: turned through the 1 mm gap, and the tip at most 2 mm (two collision
    // margins) further: what the iterative joint and contact rows yield at the rated force
    // (1.3 mm for the 2F-85's 235 N at 25 iterations, none at 400; measured).
    const double q = rig.hand->joint_position(RigidGripper::kFirstFingerLink + 2 * side);
    EXPECT_GT(q, 0.001 / rig.lever_m - 1e-4) << name;
    EXPECT_LT(q, 0.003 / rig.lever_m) << name;
  }
}

TEST(RigidGripper, StalledTipForceIsTheDeclaredForceLacqueyFetch) {
  expect_tip_force("lacquey_fetch", false);
  expect_tip_force("lacquey_fetch", true);
}
TEST(RigidGripper, StalledTipForceIsTheDeclaredForceRobotiq2F85) {
  expect_tip_force("robotiq_2f85", false);
  expect_tip_force("robotiq_2f85", true);
}
TEST(RigidGripper, StalledTipForceIsTheDeclaredForceRobotiq3F) {
  expect_tip_force("robotiq_3f", false);
  expect_tip_force("robotiq_3f", true);
}

/// Every finger joint value of a traced check [rad], steps in order, joints 2..5 per step.
std::vector<std::vector<double>> traced_finger_angles(const Scene& scene, const Grasp& grasp, const GripperModel& g,
                                                      CheckResult* result) {
  const auto file = std::filesystem::temp_directory_path() / ("rigid_gripper_limits_" + g.name + ".jsonl");
  CheckConfig config;
  config.trace_stride = 1;
  *result = t::check(scene, grasp, g, config, 1, file);
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::vector<double>> q;
  while (std::getline(in, line)) {
    const Json frame = Json::parse(line);
    std::vector<double> step;
    for (std::size_t j = 2; j < frame.at("q").size(); ++j) step.push_back(frame.at("q")[j].get<double>());
    q.push_back(step);
  }
  std::filesystem::remove(file);
  return q;
}

// The stops are hard (speculative rows: a gap closes within a step, never beyond): within
// 10 mrad (under 1 mm at a 9 cm fingertip, the collision margin) of [0, max] all along. Two
// runs that press the stops: closing on nothing (every joint onto its upper stop) and the
// 2F-85 on the shipped mug (its distal contact levers each proximal back onto its lower stop).
void expect_within_stops(const Scene& scene, const Grasp& grasp, const GripperModel& g, bool reaches_upper) {
  const CheckConfig c;
  CheckResult r;
  const auto q = traced_finger_angles(scene, grasp, g, &r);
  ASSERT_EQ(r.status, Status::ok) << r.message;
  ASSERT_FALSE(q.empty());
  const double tol = 0.01;
  double max_seen[4] = {-1, -1, -1, -1};
  for (const auto& step : q) {
    ASSERT_EQ(step.size(), 4u);
    for (int j = 0; j < 4; ++j) {
      const double upper = j % 2 == 0 ? c.proximal_max_angle_rad : c.distal_max_angle_rad;
      EXPECT_GE(step[j], -tol) << g.name << " joint " << j;
      EXPECT_LE(step[j], upper + tol) << g.name << " joint " << j;
      max_seen[j] = std::max(max_seen[j], step[j]);
    }
  }
  for (int j = 0; j < 4 && reaches_upper; ++j) {
    EXPECT_GT(max_seen[j], (j % 2 == 0 ? c.proximal_max_angle_rad : c.distal_max_angle_rad) - tol) << g.name;
  }
}

TEST(RigidGripper, ClosingOnNothingStopsEveryJointAtItsUpperStop) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0, 0, 0.025);
  const Scene scene = t::table_scene(make_object("box5", make_box_mesh(Eigen::Vector3d::Constant(0.05)), 0.1, 0.8), T);
  for (const char* name : {"lacquey_fetch", "robotiq_2f85", "robotiq_3f"}) {
    // Far beside the box, palm high above the table: the fingers close on nothing.
    expect_within_stops(scene, t::top_down_grasp({0.4, 0, 0.3}), shipped_gripper(name), true);
  }
}

TEST(RigidGripper, StrongHandOnTheMugStaysWithinItsStops) {
  const Scene scene = t::table_scene(load_object(GRASPBENCH_SOURCE_DIR "/objects/mug/object.yaml"),
                                     Eigen::Isometry3d::Identity());
  expect_within_stops(scene, t::side_grasp({0, 0, 0.05}), shipped_gripper("robotiq_2f85"), false);
}

}  // namespace
}  // namespace graspbench::bullet_check
