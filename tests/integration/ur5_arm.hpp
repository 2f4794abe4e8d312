#pragma once
// The committed UR5 (robots/ur5) on sim_arm as a test robot, with a small gripper mounted: for the
// integration tests of the framework with sim_arm and ompl together.
#include "sim_arm.hpp"

#include <filesystem>
#include <memory>

namespace graspbench::test {

inline std::unique_ptr<sim_arm::SimArm> make_ur5() {
  sim_arm::SimArmConfig c;
  c.urdf_file = std::filesystem::path(GRASPBENCH_SOURCE_DIR) / "robots/ur5/ur5.urdf";
  c.sidecar = std::filesystem::path(GRASPBENCH_SOURCE_DIR) / "robots/ur5/ur5.yaml";
  auto arm = std::make_unique<sim_arm::SimArm>(c);
  GripperModel g;
  g.type = GripperType::parallel_jaw;
  g.palm_size_m = Eigen::Vector3d(0.08, 0.10, 0.06);
  g.palm_offset_m = 0.06;
  g.max_opening_m = 0.08;
  g.finger_depth_m = 0.06;
  g.finger_thickness_m = 0.012;
  g.T_flange_grasp.translation() = Eigen::Vector3d(0, 0, 0.12);
  arm->mount_gripper(g);
  return arm;
}

/// An open-space query: table under the arm, from home to a configuration turned and lowered.
inline JointVector open_space_goal() {
  JointVector goal(6);
  goal << 2.0, -1.0, 1.2, -1.8, -1.57, 0.5;
  return goal;
}

}  // namespace graspbench::test
