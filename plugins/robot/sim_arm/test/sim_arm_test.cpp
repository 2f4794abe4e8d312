// Known-answer and property tests of the sim_arm backend on the committed UR5 model.
#include "sim_arm.hpp"

#include <graspbench/rng.hpp>
#include <gtest/gtest.h>

#include <random>
#include <thread>

namespace graspbench::sim_arm {
namespace {

const std::filesystem::path kUrdf = std::filesystem::path(GRASPBENCH_SOURCE_DIR) / "robots/ur5/ur5.urdf";
const std::filesystem::path kSidecar = std::filesystem::path(GRASPBENCH_SOURCE_DIR) / "robots/ur5/ur5.yaml";

SimArmConfig ur5_config() {
  SimArmConfig c;
  c.urdf_file = kUrdf;
  c.sidecar = kSidecar;
  return c;
}

JointVector random_q(Rng& rng, double range = M_PI) {
  auto u = [&](Rng& r) { return uniform_real(r, -range, range); };
  JointVector q(6);
  for (int i = 0; i < 6; ++i) q[i] = u(rng);
  return q;
}

GripperModel test_gripper() {
  GripperModel g;
  g.name = "test_parallel";
  g.type = GripperType::parallel_jaw;
  g.palm_size_m = Eigen::Vector3d(0.08, 0.10, 0.06);
  g.palm_offset_m = 0.06;
  g.max_opening_m = 0.08;
  g.finger_depth_m = 0.06;
  g.finger_thickness_m = 0.012;
  g.T_flange_grasp = Eigen::Isometry3d::Identity();
  g.T_flange_grasp.translation() = Eigen::Vector3d(0, 0, 0.06 + 0.06);  // palm face 0.06 in front of the flange
  return g;
}

double pose_distance(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff();
}

TEST(ArmModel, ForwardKinematicsMatchesDhAtKnownConfigurations) {
  const SimArm arm(ur5_config());
  const UrDh dh = *arm.model().ur_dh();
  // q = 0: stretched along -x (DH convention), flange at (a2 + a3, -(d4 + d6), d1 - d5), z6 = -y0.
  const Eigen::Isometry3d T0 = arm.model().tip_pose(JointVector::Zero(6));
  EXPECT_NEAR(T0.translation().x(), -0.81725, 1e-9);
  EXPECT_NEAR(T0.translation().y(), -0.19145, 1e-9);
  EXPECT_NEAR(T0.translation().z(), 0.089159 - 0.09465, 1e-9);
  EXPECT_NEAR(T0.linear().col(2).y(), -1.0, 1e-9);
  // q2 = -π/2: the upper arm points straight up; the flange is a2 + a3 above the shoulder.
  JointVector up = JointVector::Zero(6);
  up[1] = -M_PI / 2;
  EXPECT_NEAR(arm.model().tip_pose(up).translation().z(), 0.089159 + 0.81725 - 0.09465 * 0.0, 0.1);
  EXPECT_NEAR((arm.model().tip_pose(up).translation() - ur_dh_forward(dh, up).translation()).norm(), 0, 1e-9);
  Rng rng(1);
  for (int i = 0; i < 200; ++i) {
    const JointVector q = random_q(rng);
    EXPECT_LT(pose_distance(arm.model().tip_pose(q), ur_dh_forward(dh, q)), 1e-9);
  }
}

TEST(ArmModel, JacobianMatchesFiniteDifferences) {
  const SimArm arm(ur5_config());
  Rng rng(2);
  const JointVector q = random_q(rng);
  const auto J = arm.model().tip_jacobian(q);
  for (int i = 0; i < 6; ++i) {
    JointVector dq = q;
    dq[i] += 1e-7;
    const Eigen::Vector3d v = (arm.model().tip_pose(dq).translation() - arm.model().tip_pose(q).translation()) / 1e-7;
    EXPECT_LT((v - J.col(i).head<3>()).norm(), 1e-5);
  }
}

TEST(SimArm, AnalyticIkRoundTripAllSolutionsValid) {
  SimArm arm(ur5_config());
  Rng rng(3);
  int total_solutions = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const JointVector q = random_q(rng);
    const Eigen::Isometry3d T = arm.forward_kinematics(q);
    const auto solutions = arm.inverse_kinematics(T, q);
    ASSERT_FALSE(solutions.empty()) << "trial " << trial;
    total_solutions += static_cast<int>(solutions.size());
    for (const auto& s : solutions) {
      EXPECT_LT(pose_distance(arm.forward_kinematics(s), T), 1e-6);
      EXPECT_TRUE(arm.model().within_limits(s));
    }
    // Closest to the seed first: the seed itself is a solution.
    EXPECT_LT((solutions.front() - q).norm(), 1e-6) << "trial " << trial;
    for (std::size_t k = 1; k < solutions.size(); ++k)
      EXPECT_LE((solutions[k - 1] - q).norm(), (solutions[k] - q).norm() + 1e-12);
  }
  // A generic pose of a UR arm has 8 solutions (each angle unique within ±π).
  EXPECT_GT(total_solutions, 300 * 6);
}

TEST(SimArm, IkWithMountedGripperAndBasePose) {
  SimArm arm(ur5_config());
  arm.mount_gripper(test_gripper());
  Scene scene;
  scene.T_world_robot_base.translation() = Eigen::Vector3d(0.3, -0.2, 0.75);
  scene.T_world_robot_base.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  arm.set_scene(scene);
  Rng rng(4);
  for (int trial = 0; trial < 50; ++trial) {
    const JointVector q = random_q(rng);
    const Eigen::Isometry3d T = arm.forward_kinematics(q);
    EXPECT_LT(pose_distance(T, arm.flange_pose(q) * test_gripper().T_flange_grasp), 1e-12);
    const auto solutions = arm.inverse_kinematics(T, q);
    ASSERT_FALSE(solutions.empty());
    EXPECT_LT((solutions.front() - q).norm(), 1e-6);
  }
  // Out of reach: 3 m from the base.
  Eigen::Isometry3d far = scene.T_world_robot_base;
  far.translation() += Eigen::Vector3d(3, 0, 0);
  EXPECT_TRUE(arm.inverse_kinematics(far, arm.home_configuration()).empty());
}

TEST(SimArm, NumericIkFallbackRoundTrip) {
  SimArmConfig config = ur5_config();
  config.sidecar = std::filesystem::path("/nonexistent/none.yaml");  // no closed form
  SimArm arm(config);
  ASSERT_FALSE(arm.model().ur_dh().has_value());
  Rng rng(5);
  for (int trial = 0; trial < 10; ++trial) {
    const JointVector q = random_q(rng, 2.5);
    const Eigen::Isometry3d T = arm.forward_kinematics(q);
    JointVector seed = q;
    seed.array() += 0.2;
    const auto solutions = arm.inverse_kinematics(T, seed);
    ASSERT_FALSE(solutions.empty()) << "trial " << trial;
    for (const auto& s : solutions) {
      EXPECT_LT(pose_distance(arm.forward_kinematics(s), T), 1e-6);
      EXPECT_TRUE(arm.model().within_limits(s));
    }
  }
}

TEST(SimArm, ObstacleCollisionAndFreeConfiguration) {
  SimArm arm(ur5_config());
  arm.mount_gripper(test_gripper());
  const JointVector q0 = JointVector::Zero(6);
  const JointVector home = arm.home_configuration();
  EXPECT_FALSE(arm.in_collision(home)) << "home must be free in an empty world";
  EXPECT_FALSE(arm.in_collision(q0));
  Scene scene;
  Obstacle box;
  box.name = "block";
  box.box_size_m = Eigen::Vector3d(0.1, 0.1, 0.1);
  box.T_world_obstacle.translation() = Eigen::Vector3d(-0.6, -0.1, 0.09);  // on the forearm at q = 0
  scene.obstacles.push_back(box);
  arm.set_scene(scene);
  EXPECT_TRUE(arm.in_collision(q0));
  const auto c = arm.contacts(q0);
  ASSERT_FALSE(c.empty());
  EXPECT_EQ(c.front().second, "world");
  EXPECT_FALSE(arm.in_collision(home));
  // Turn the arm away by 90 degrees about the base: free.
  JointVector turned = q0;
  turned[0] = M_PI / 2;
  EXPECT_FALSE(arm.in_collision(turned));
  // A table top just below the base: the base is ignored, the rest stays clear at home.
  Scene tabled;
  tabled.table = Table{};
  tabled.table->T_world_top = Eigen::Isometry3d::Identity();
  arm.set_scene(tabled);
  EXPECT_FALSE(arm.in_collision(home));
  JointVector down = home;
  down[1] = 0.3;  // shoulder lifted below the horizontal: the arm goes through the table
  EXPECT_TRUE(arm.in_collision(down));
}

TEST(SimArm, KnownSelfCollisionsAreFound) {
  SimArm arm(ur5_config());
  arm.mount_gripper(test_gripper());
  EXPECT_GT(arm.self_pair_count(), 10u);
  // Elbow folded back completely: the wrist comes down onto the shoulder and upper arm.
  JointVector folded = arm.home_configuration();
  folded[2] = 3.05;
  const auto c = arm.contacts(folded);
  ASSERT_FALSE(c.empty());
  bool wrist_on_arm = false;
  for (const auto& [a, b] : c) {
    const bool lower = a.find("wrist") == 0 || a == "gripper" || b.find("wrist") == 0 || b == "gripper";
    const bool upper = a == "upper_arm_link" || a == "shoulder_link" || b == "upper_arm_link" || b == "shoulder_link" ||
                       a == "base_link" || b == "base_link";
    wrist_on_arm = wrist_on_arm || (lower && upper);
    EXPECT_NE(b, "world");
  }
  EXPECT_TRUE(wrist_on_arm);
  // Elbow folded to 2.6 rad and wrist_1 turned by +0.57 rad from home: the gripper swings into
  // the shoulder housing.
  JointVector back = arm.home_configuration();
  back[2] = 2.6;
  back[3] = -1.0;
  bool gripper_on_shoulder = false;
  for (const auto& [a, b] : arm.contacts(back))
    gripper_on_shoulder = gripper_on_shoulder || (a == "shoulder_link" && b == "gripper");
  EXPECT_TRUE(gripper_on_shoulder);
  // Free in home, and with the elbow at a right angle whatever the wrist does (the wrist housings
  // clear the forearm tube).
  EXPECT_TRUE(arm.contacts(arm.home_configuration()).empty());
  for (double q4 = -M_PI; q4 <= M_PI; q4 += 0.25) {
    JointVector q = arm.home_configuration();
    q[3] = q4;
    for (const auto& [a, b] : arm.contacts(q)) EXPECT_NE(a + b, "forearm_linkwrist_3_link") << q4;
  }
}

TEST(SimArm, InCollisionIsThreadSafe) {
  SimArm arm(ur5_config());
  arm.mount_gripper(test_gripper());
  Scene scene;
  scene.table = Table{};
  arm.set_scene(scene);
  Rng rng(6);
  std::vector<JointVector> qs;
  std::vector<char> expected;
  for (int i = 0; i < 2000; ++i) {
    qs.push_back(random_q(rng));
    expected.push_back(arm.in_collision(qs.back()));
  }
  std::vector<char> a(qs.size()), b(qs.size());
  std::thread ta([&] { for (std::size_t i = 0; i < qs.size(); ++i) a[i] = arm.in_collision(qs[i]); });
  std::thread tb([&] { for (std::size_t i = qs.size(); i-- > 0;) b[i] = arm.in_collision(qs[i]); });
  ta.join();
  tb.join();
  EXPECT_EQ(a, expected);
  EXPECT_EQ(b, expected);
  int colliding = 0;
  for (char e : expected) colliding += e;
  EXPECT_GT(colliding, 100);
  EXPECT_LT(colliding, 1900);
}

TEST(SimArm, ExecuteStopsBeforeAnObstacleAndTimesFromVelocityLimits) {
  SimArm arm(ur5_config());
  const JointVector home = arm.home_configuration();
  JointVector goal = home;
  goal[0] = 1.0;
  Trajectory path;
  path.waypoints = {home, goal};
  ExecutionResult free_run = arm.execute(path);
  EXPECT_EQ(free_run.status, Status::ok);
  EXPECT_NEAR(free_run.duration_s, 1.0 / M_PI, 1e-9);  // 1 rad at 180 deg/s
  EXPECT_LT((free_run.reached - goal).norm(), 1e-12);

  // An obstacle in the swept path of the flange, between home and goal.
  const Eigen::Isometry3d T_mid = arm.flange_pose([&] { JointVector m = home; m[0] = 0.5; return m; }());
  Scene scene;
  Obstacle post;
  post.box_size_m = Eigen::Vector3d(0.05, 0.05, 0.05);
  post.T_world_obstacle.translation() = T_mid.translation();
  scene.obstacles.push_back(post);
  arm.set_scene(scene);
  ExecutionResult blocked = arm.execute(path);
  EXPECT_EQ(blocked.status, Status::no_result);
  EXPECT_FALSE(arm.in_collision(blocked.reached));
  EXPECT_GT(blocked.reached[0], 0.05);
  EXPECT_LT(blocked.reached[0], 0.5);
  EXPECT_LT(blocked.duration_s, 0.5 / M_PI);
}

TEST(SphereCover, EveryPointOfTheShapeIsInASphere) {
  Rng rng(8);
  auto u = [](Rng& r) { return uniform_real(r, -1.0, 1.0); };
  std::vector<Shape> shapes(3);
  shapes[0].type = Shape::Type::cylinder;
  shapes[0].radius_m = 0.06;
  shapes[0].length_m = 0.425;
  shapes[1].type = Shape::Type::box;
  shapes[1].box_size_m = Eigen::Vector3d(0.04, 0.02, 0.1);
  shapes[2].type = Shape::Type::box;
  shapes[2].box_size_m = Eigen::Vector3d(0.09, 0.07, 0.06);
  shapes[2].T_link_shape.translation() = Eigen::Vector3d(0.1, 0, 0.2);
  for (const Shape& shape : shapes) {
    const SphereCover c = cover_with_spheres(shape);
    for (int k = 0; k < 20000; ++k) {
      Eigen::Vector3d p;
      if (shape.type == Shape::Type::cylinder) {
        Eigen::Vector2d xy(u(rng), u(rng));
        if (xy.norm() > 1) continue;
        p << shape.radius_m * xy, 0.5 * shape.length_m * u(rng);
      } else {
        p = 0.5 * shape.box_size_m.cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
      }
      p = shape.T_link_shape * p;
      bool inside = false;
      for (std::size_t i = 0; i < c.centres.size() && !inside; ++i) inside = (p - c.centres[i]).norm() <= c.radii[i];
      ASSERT_TRUE(inside) << p.transpose();
      ASSERT_LE((p - c.bound_centre).norm(), c.bound_radius + 1e-12);
    }
  }
}

TEST(SimArm, SphereModelNeverMissesAnFclCollision) {
  SimArmConfig config = ur5_config();
  config.collision_model = "fcl";
  SimArm fcl_arm(config);
  config.collision_model = "spheres";
  SimArm sphere_arm(config);
  config.collision_model = "spheres_fcl";
  SimArm hybrid_arm(config);
  Scene scene;
  scene.table = Table{};
  for (int i = 0; i < 6; ++i) {
    Obstacle box;
    box.box_size_m = Eigen::Vector3d(0.1, 0.2, 0.4);
    box.T_world_obstacle.translation() = Eigen::Vector3d(0.55 * std::cos(i * 1.05), 0.55 * std::sin(i * 1.05), 0.2);
    box.T_world_obstacle.linear() = Eigen::AngleAxisd(0.3 * i, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    scene.obstacles.push_back(box);
  }
  for (SimArm* arm : {&fcl_arm, &sphere_arm, &hybrid_arm}) {
    arm->mount_gripper(test_gripper());
    arm->set_scene(scene);
  }
  Rng rng(9);
  int fcl_free = 0, sphere_rejects_free = 0;
  for (int k = 0; k < 4000; ++k) {
    const JointVector q = random_q(rng);
    const bool exact = fcl_arm.in_collision(q);
    const bool spheres = sphere_arm.in_collision(q);
    if (exact) {
      ASSERT_TRUE(spheres) << "the sphere model missed a collision at " << q.transpose();
    }
    EXPECT_EQ(hybrid_arm.in_collision(q), exact);
    fcl_free += !exact;
    sphere_rejects_free += !exact && spheres;
  }
  ASSERT_GT(fcl_free, 100);
  // Conservative but useful: most free configurations stay free.
  EXPECT_LT(static_cast<double>(sphere_rejects_free) / fcl_free, 0.5);
}

}  // namespace
}  // namespace graspbench::sim_arm
