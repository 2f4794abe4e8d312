#pragma once
// Scenes, objects and grippers built in code for the bullet_check tests and benchmark. Boxes,
// cylinders and object models come from <graspbench/primitives.hpp>; only the cup is built here.
#include "bullet_checker.hpp"

#include <graspbench/types.hpp>

#include <cstdint>
#include <filesystem>

namespace graspbench::bullet_check::testing {

/// Closed mug-like cup (open at the top, concave): outer radius, wall, height, base thickness.
Mesh cup_mesh(double radius_m, double wall_m, double height_m, double base_m, int segments, int rings);

/// A scene with a 1.2 x 0.8 m table whose top is z = 0 and `object` placed at T_world_object.
Scene table_scene(ObjectModel object, const Eigen::Isometry3d& T_world_object);

/// A parallel-jaw gripper like a Robotiq 2F-85: 85 mm opening, 40 N.
GripperModel parallel_jaw(double max_grip_force_n = 40.0);
/// A two-finger, two-phalanx under-actuated gripper in the spirit of the Lacquey Fetch.
GripperModel underactuated();

/// Grasp frame for a top-down grasp at `centre_world`, closing along world y.
Grasp top_down_grasp(const Eigen::Vector3d& centre_world);
/// Grasp frame for a horizontal grasp approaching along world +x, closing along world y.
Grasp side_grasp(const Eigen::Vector3d& centre_world);

/// One check of `grasp` on the scene's first object with an Rng of `seed`; its trace goes to
/// `trace_file` when that is not empty.
CheckResult check(const Scene& scene, const Grasp& grasp, const GripperModel& gripper,
                  const CheckConfig& config = CheckConfig{}, std::uint64_t seed = 1,
                  const std::filesystem::path& trace_file = {});

}  // namespace graspbench::bullet_check::testing
