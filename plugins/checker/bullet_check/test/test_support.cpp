#include "test_support.hpp"

#include <graspbench/rng.hpp>

#include <cmath>

namespace graspbench::bullet_check::testing {

Mesh cup_mesh(double radius_m, double wall_m, double height_m, double base_m, int segments, int rings) {
  // A surface of revolution: profile from the outer bottom centre, up the outside, over the
  // rim, down the inside, to the inner bottom centre. `rings` subdivides each wall vertically.
  std::vector<Eigen::Vector2d> profile;  // (r, z)
  profile.emplace_back(0.0, 0.0);
  for (int i = 0; i <= rings; ++i) profile.emplace_back(radius_m, height_m * i / rings);
  const double ri = radius_m - wall_m;
  for (int i = rings; i >= 0; --i) profile.emplace_back(ri, base_m + (height_m - base_m) * i / rings);
  profile.emplace_back(0.0, base_m);
  Mesh m;
  const int np = static_cast<int>(profile.size());
  // Poles (r = 0) are single vertices.
  std::vector<std::vector<int>> idx(np);
  for (int p = 0; p < np; ++p) {
    if (profile[p].x() == 0.0) {
      idx[p].assign(segments, static_cast<int>(m.vertices_m.size()));
      m.vertices_m.emplace_back(0, 0, profile[p].y());
      continue;
    }
    for (int s = 0; s < segments; ++s) {
      const double a = 2 * M_PI * s / segments;
      idx[p].push_back(static_cast<int>(m.vertices_m.size()));
      m.vertices_m.emplace_back(profile[p].x() * std::cos(a), profile[p].x() * std::sin(a), profile[p].y());
    }
  }
  for (int p = 0; p + 1 < np; ++p) {
    for (int s = 0; s < segments; ++s) {
      const int t = (s + 1) % segments;
      const int a = idx[p][s], b = idx[p][t], c = idx[p + 1][t], d = idx[p + 1][s];
      // Profile runs so that (a, b, c) is counter-clockwise seen from outside.
      if (a != b) m.triangles.emplace_back(a, b, c);
      if (c != d) m.triangles.emplace_back(a, c, d);
    }
  }
  return m;
}

Scene table_scene(ObjectModel object, const Eigen::Isometry3d& T_world_object) {
  Scene s;
  s.name = "test_table";
  Table t;  // top at z = 0
  s.table = t;
  SceneObject so;
  so.model = std::move(object);
  so.T_world_object = T_world_object;
  s.objects.push_back(std::move(so));
  return s;
}

GripperModel parallel_jaw(double max_grip_force_n) {
  GripperModel g;
  g.name = "test_parallel";
  g.type = GripperType::parallel_jaw;
  g.width_m = 0.022;
  g.finger_thickness_m = 0.01;
  g.max_opening_m = 0.085;
  g.finger_depth_m = 0.05;
  g.max_grip_force_n = max_grip_force_n;
  g.palm_size_m = Eigen::Vector3d(0.04, 0.12, 0.05);
  g.palm_offset_m = 0.035;  // pads span z_G in [-0.035, 0.015]
  g.mass_kg = 0.9;
  return g;
}

GripperModel underactuated() {
  GripperModel g;
  g.name = "test_underactuated";
  g.type = GripperType::under_actuated;
  g.max_opening_m = 0.09;  // fingers' inner faces at +-0.045
  g.width_m = 0.03;
  g.finger_thickness_m = 0.012;
  g.proximal_length_m = 0.055;
  g.distal_length_m = 0.04;
  g.max_grip_force_n = 40.0;
  g.palm_size_m = Eigen::Vector3d(0.05, 0.13, 0.04);
  g.palm_offset_m = 0.05;
  g.mass_kg = 0.6;
  return g;
}

Grasp top_down_grasp(const Eigen::Vector3d& centre_world) {
  Grasp g;
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d(-1, 0, 0);  // x_G = y_G x z_G
  R.col(1) = Eigen::Vector3d(0, 1, 0);   // closing along world y
  R.col(2) = Eigen::Vector3d(0, 0, -1);  // approach downwards
  g.T_world_grasp.linear() = R;
  g.T_world_grasp.translation() = centre_world;
  return g;
}

Grasp side_grasp(const Eigen::Vector3d& centre_world) {
  Grasp g;
  Eigen::Matrix3d R;
  R.col(1) = Eigen::Vector3d(0, 1, 0);  // closing along world y
  R.col(2) = Eigen::Vector3d(1, 0, 0);  // approach along world +x
  R.col(0) = R.col(1).cross(R.col(2));  // = world -z... (0,1,0)x(1,0,0) = (0,0,-1)
  g.T_world_grasp.linear() = R;
  g.T_world_grasp.translation() = centre_world;
  return g;
}

CheckResult check(const Scene& scene, const Grasp& grasp, const GripperModel& gripper, const CheckConfig& config,
                  std::uint64_t seed, const std::filesystem::path& trace_file) {
  CheckRequest request;
  request.scene = &scene;
  request.grasp = &grasp;
  request.gripper = &gripper;
  request.trace_file = trace_file;
  Rng rng(seed);
  return run_check(config, request, rng);
}

}  // namespace graspbench::bullet_check::testing
