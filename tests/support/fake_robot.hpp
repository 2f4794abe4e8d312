#pragma once
// A robot backend for testing planners and the framework without a real arm: a Cartesian gantry
// whose six joints are the flange's position (x, y, z [m]) and orientation (roll, pitch, yaw
// [rad], URDF's extrinsic X-Y-Z) in the world. Its collision body is a sphere around the flange
// origin; it collides with the scene's table (box), obstacles (oriented boxes) and objects
// (their mesh's bounding box). Kinematics are exact and closed form, so a test's expected
// outcome follows from geometry alone.
#include <graspbench/robot_backend.hpp>

namespace graspbench::test {

class GantryRobot final : public RobotBackend {
 public:
  struct Config {
    Eigen::Vector3d lower_m{-1.0, -1.0, -0.2};  ///< flange position limits
    Eigen::Vector3d upper_m{1.0, 1.0, 1.2};
    double tool_radius_m = 0.05;                ///< the collision sphere around the flange origin
    double max_speed = 1.0;                     ///< every joint [m/s] or [rad/s]
    double check_step = 0.005;                  ///< joint-space step of execute()'s checks
  };
  GantryRobot();
  explicit GantryRobot(Config config);

  void set_scene(const Scene& scene) override { scene_ = scene; }
  void mount_gripper(const GripperModel& gripper) override { T_flange_grasp_ = gripper.T_flange_grasp; }
  int dof() const override { return 6; }
  std::vector<std::string> joint_names() const override;
  std::vector<JointLimit> joint_limits() const override;
  /// The flange 0.5 m above the base origin, all angles 0 (tool axis along +z).
  JointVector home_configuration() const override;
  Eigen::Isometry3d forward_kinematics(const JointVector& q) const override;
  std::vector<JointVector> inverse_kinematics(const Eigen::Isometry3d& T_world_grasp,
                                              const JointVector& seed) const override;
  bool in_collision(const JointVector& q) const override;
  ExecutionResult execute(const Trajectory& path) override;

 private:
  Config config_;
  Scene scene_;
  Eigen::Isometry3d T_flange_grasp_ = Eigen::Isometry3d::Identity();
};

}  // namespace graspbench::test
