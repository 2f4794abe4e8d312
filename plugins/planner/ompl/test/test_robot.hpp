#pragma once
// The planner's tests plan on the test-support gantry (tests/support/fake_robot.hpp), never on
// another plugin: the answers follow from the gantry's closed-form geometry.
#include "fake_robot.hpp"

#include <memory>

namespace graspbench::test {

/// The gantry over a 2 m x 2 m table whose top is the world's z = 0.
inline std::unique_ptr<GantryRobot> make_robot() {
  auto robot = std::make_unique<GantryRobot>();
  Scene scene;
  scene.table = Table{};
  scene.table->size_m = Eigen::Vector2d(2.0, 2.0);
  robot->set_scene(scene);
  return robot;
}

/// An open-space query from home: moved, lowered and turned about every axis.
inline JointVector open_space_goal() {
  JointVector goal(6);
  goal << 0.6, -0.4, 0.3, 0.5, -0.3, 1.0;
  return goal;
}

}  // namespace graspbench::test
