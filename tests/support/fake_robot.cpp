#include "fake_robot.hpp"

#include <graspbench/config.hpp>

#include <algorithm>
#include <cmath>

namespace graspbench::test {

namespace {

/// Does the sphere (centre, radius) touch the box of `size` centred at T_world_box?
bool sphere_touches_box(const Eigen::Vector3d& centre_world, double radius, const Eigen::Isometry3d& T_world_box,
                        const Eigen::Vector3d& size) {
  const Eigen::Vector3d c = T_world_box.inverse() * centre_world;
  const Eigen::Vector3d h = size / 2;
  const Eigen::Vector3d closest = c.cwiseMax(-h).cwiseMin(h);
  return (c - closest).norm() <= radius;
}

}  // namespace

GantryRobot::GantryRobot() : GantryRobot(Config{}) {}

GantryRobot::GantryRobot(Config config) : config_(std::move(config)) {}

std::vector<std::string> GantryRobot::joint_names() const { return {"x", "y", "z", "roll", "pitch", "yaw"}; }

std::vector<JointLimit> GantryRobot::joint_limits() const {
  std::vector<JointLimit> limits;
  for (int i = 0; i < 3; ++i) limits.push_back({config_.lower_m[i], config_.upper_m[i], config_.max_speed});
  for (int i = 0; i < 3; ++i) limits.push_back({-M_PI, M_PI, config_.max_speed});
  return limits;
}

JointVector GantryRobot::home_configuration() const {
  JointVector q = JointVector::Zero(6);
  q[2] = 0.5;
  return q;
}

Eigen::Isometry3d GantryRobot::forward_kinematics(const JointVector& q) const {
  Eigen::Isometry3d T_world_flange = Eigen::Isometry3d::Identity();
  T_world_flange.translation() = q.head<3>();
  T_world_flange.linear() = rotation_from_rpy(q.segment<3>(3));
  return scene_.T_world_robot_base * T_world_flange * T_flange_grasp_;
}

std::vector<JointVector> GantryRobot::inverse_kinematics(const Eigen::Isometry3d& T_world_grasp,
                                                         const JointVector&) const {
  const Eigen::Isometry3d T = scene_.T_world_robot_base.inverse() * T_world_grasp * T_flange_grasp_.inverse();
  const Eigen::Matrix3d& R = T.linear();
  // R = Rz(yaw) Ry(pitch) Rx(roll); the one solution with pitch in [-pi/2, pi/2].
  JointVector q(6);
  q.head<3>() = T.translation();
  q[3] = std::atan2(R(2, 1), R(2, 2));
  q[4] = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  q[5] = std::atan2(R(1, 0), R(0, 0));
  for (int i = 0; i < 3; ++i)
    if (q[i] < config_.lower_m[i] || q[i] > config_.upper_m[i]) return {};
  return {q};
}

bool GantryRobot::in_collision(const JointVector& q) const {
  const Eigen::Vector3d p = scene_.T_world_robot_base * Eigen::Vector3d(q.head<3>());
  const double r = config_.tool_radius_m;
  if (scene_.table) {
    Eigen::Isometry3d T_world_box = scene_.table->T_world_top;
    T_world_box.translate(Eigen::Vector3d(0, 0, -scene_.table->thickness_m / 2));
    const Eigen::Vector3d size(scene_.table->size_m.x(), scene_.table->size_m.y(), scene_.table->thickness_m);
    if (sphere_touches_box(p, r, T_world_box, size)) return true;
  }
  for (const auto& o : scene_.obstacles)
    if (sphere_touches_box(p, r, o.T_world_obstacle, o.box_size_m)) return true;
  for (const auto& o : scene_.objects) {
    const auto& v = o.model.mesh_object.vertices_m;
    if (v.empty()) continue;
    Eigen::Vector3d lo = v.front(), hi = v.front();
    for (const auto& x : v) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
    Eigen::Isometry3d T_world_box = o.T_world_object;
    T_world_box.translate((lo + hi) / 2);
    if (sphere_touches_box(p, r, T_world_box, hi - lo)) return true;
  }
  return false;
}

ExecutionResult GantryRobot::execute(const Trajectory& path) {
  ExecutionResult r;
  if (path.waypoints.empty()) return r;
  r.reached = path.waypoints.front();
  for (std::size_t i = 0; i < path.waypoints.size(); ++i) {
    const JointVector& a = i ? path.waypoints[i - 1] : path.waypoints[0];
    const JointVector& b = path.waypoints[i];
    const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / config_.check_step)));
    for (int k = 0; k <= steps; ++k) {
      const JointVector q = a + (b - a) * (double(k) / steps);
      if (in_collision(q)) {
        r.status = Status::no_result;
        r.message = "collision at waypoint " + std::to_string(i);
        return r;
      }
      r.reached = q;
    }
    r.duration_s += (b - a).cwiseAbs().maxCoeff() / config_.max_speed;
  }
  return r;
}

}  // namespace graspbench::test
