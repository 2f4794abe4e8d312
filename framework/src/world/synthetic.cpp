#include <graspbench/synthetic.hpp>

#include <cmath>
#include <limits>

namespace graspbench {

namespace {
/// Ray-box intersection (slab method), returns the entry distance along the ray or +inf.
float hit_box(const Eigen::Vector3f& dir, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
  float t_near = 0.0f, t_far = std::numeric_limits<float>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (std::abs(dir[a]) < 1e-12f) {
      if (0.0f < lo[a] || 0.0f > hi[a]) return std::numeric_limits<float>::infinity();
      continue;
    }
    float t0 = lo[a] / dir[a], t1 = hi[a] / dir[a];
    if (t0 > t1) std::swap(t0, t1);
    t_near = std::max(t_near, t0);
    t_far = std::min(t_far, t1);
  }
  return t_near <= t_far ? t_near : std::numeric_limits<float>::infinity();
}
}  // namespace

SensorFrame make_table_frame(const TableFrameSpec& spec) {
  const CameraIntrinsics& k = spec.intrinsics;
  SensorFrame frame;
  frame.intrinsics = k;
  frame.cloud_camera.width = k.width_px;
  frame.cloud_camera.height = k.height_px;
  frame.cloud_camera.points.reserve(static_cast<std::size_t>(k.width_px) * k.height_px);
  const float table_z = static_cast<float>(spec.table_distance_m);
  const Eigen::Vector3f half = (0.5 * spec.box_size_m).cast<float>();
  const Eigen::Vector3f box_lo(static_cast<float>(spec.box_centre_m.x()) - half.x(),
                               static_cast<float>(spec.box_centre_m.y()) - half.y(), table_z - 2.0f * half.z());
  const Eigen::Vector3f box_hi(static_cast<float>(spec.box_centre_m.x()) + half.x(),
                               static_cast<float>(spec.box_centre_m.y()) + half.y(), table_z);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::uint32_t v = 0; v < k.height_px; ++v) {
    for (std::uint32_t u = 0; u < k.width_px; ++u) {
      const Eigen::Vector3f dir(static_cast<float>((u - k.cx_px) / k.fx_px), static_cast<float>((v - k.cy_px) / k.fy_px), 1.0f);
      const float t_box = hit_box(dir, box_lo, box_hi);
      Eigen::Vector3f p = dir * std::min(t_box, table_z);
      if ((u < 4 && v < 4) || (t_box >= table_z && std::abs(p.x()) > spec.table_half_width_m)) p.setConstant(nan);
      frame.cloud_camera.points.push_back(p);
    }
  }
  frame.T_world_camera.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  frame.T_world_camera.translation() = Eigen::Vector3d(0, 0, spec.table_distance_m);
  return frame;
}

}  // namespace graspbench

namespace graspbench {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Nearest positive t of the ray o + t d against the spec's primitive in its own frame.
double hit_primitive(const ObjectFrameSpec& s, Eigen::Vector3d o, Eigen::Vector3d d) {
  double best = kInf;
  auto consider = [&](double t) { if (t > 1e-9 && t < best) best = t; };
  switch (s.shape) {
    case ObjectFrameSpec::Shape::sphere: {
      const double r = 0.5 * s.size_m.x(), b = o.dot(d), c = o.squaredNorm() - r * r, disc = b * b - c;
      if (disc >= 0) { consider(-b - std::sqrt(disc)); consider(-b + std::sqrt(disc)); }
      return best;
    }
    case ObjectFrameSpec::Shape::cylinder: {
      if (s.lying) {  // axis along x: swap x and z
        std::swap(o.x(), o.z());
        std::swap(d.x(), d.z());
      }
      const double r = 0.5 * s.size_m.x(), h = 0.5 * s.size_m.z();
      const double a = d.x() * d.x() + d.y() * d.y(), b = o.x() * d.x() + o.y() * d.y();
      const double c = o.x() * o.x() + o.y() * o.y() - r * r;
      if (a > 1e-15 && b * b - a * c >= 0) {
        const double q = std::sqrt(b * b - a * c);
        for (double t : {(-b - q) / a, (-b + q) / a})
          if (std::abs(o.z() + t * d.z()) <= h) consider(t);
      }
      if (std::abs(d.z()) > 1e-15)
        for (double zc : {-h, h}) {
          const double t = (zc - o.z()) / d.z();
          const Eigen::Vector3d p = o + t * d;
          if (p.x() * p.x() + p.y() * p.y() <= r * r) consider(t);
        }
      return best;
    }
    case ObjectFrameSpec::Shape::box: {
      double t0 = -kInf, t1 = kInf;
      for (int i = 0; i < 3; ++i) {
        const double h = 0.5 * s.size_m[i];
        if (std::abs(d[i]) < 1e-15) {
          if (std::abs(o[i]) > h) return kInf;
          continue;
        }
        double ta = (-h - o[i]) / d[i], tb = (h - o[i]) / d[i];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
      }
      if (t0 <= t1) consider(t0);
      return best;
    }
  }
  return best;
}

double resting_half_height(const ObjectFrameSpec& s) {
  if (s.shape == ObjectFrameSpec::Shape::sphere) return 0.5 * s.size_m.x();
  if (s.shape == ObjectFrameSpec::Shape::cylinder) return s.lying ? 0.5 * s.size_m.x() : 0.5 * s.size_m.z();
  return 0.5 * s.size_m.z();
}

}  // namespace

ObjectFrame make_object_frame(const ObjectFrameSpec& spec, Rng* noise_rng) {
  ObjectFrame out;
  out.T_world_object = Eigen::Translation3d(0, 0, resting_half_height(spec)) *
                       Eigen::AngleAxisd(spec.yaw_rad, Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d target = out.T_world_object.translation();
  const Eigen::Vector3d eye = target + spec.distance_m * Eigen::Vector3d(-std::cos(spec.elevation_rad) * std::cos(spec.azimuth_rad),
                                                                         -std::cos(spec.elevation_rad) * std::sin(spec.azimuth_rad),
                                                                         std::sin(spec.elevation_rad));
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d z = (target - eye).normalized(), x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  T_world_camera.linear() << x, z.cross(x), z;
  T_world_camera.translation() = eye;
  const Eigen::Isometry3d T_object_world = out.T_world_object.inverse();
  const CameraIntrinsics& k = spec.intrinsics;
  PointCloud& cloud = out.frame.cloud_camera;
  cloud.width = k.width_px;
  cloud.height = k.height_px;
  cloud.points.reserve(std::size_t(k.width_px) * k.height_px);
  const Eigen::Vector3f nan = Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
  for (std::uint32_t v = 0; v < k.height_px; ++v)
    for (std::uint32_t u = 0; u < k.width_px; ++u) {
      const Eigen::Vector3d ray_c((u - k.cx_px) / k.fx_px, (v - k.cy_px) / k.fy_px, 1.0);
      const Eigen::Vector3d d_w = T_world_camera.linear() * ray_c.normalized();
      const double t_obj = hit_primitive(spec, T_object_world * eye, T_object_world.linear() * d_w);
      double t_table = d_w.z() < -1e-12 ? -eye.z() / d_w.z() : kInf;
      if (std::isfinite(t_table)) {
        const Eigen::Vector3d p = eye + t_table * d_w;
        if (std::abs(p.x()) > spec.table_half_size_m || std::abs(p.y()) > spec.table_half_size_m) t_table = kInf;
      }
      double t = std::min(t_obj, t_table);
      if (!std::isfinite(t)) { cloud.points.push_back(nan); continue; }
      if (noise_rng && spec.noise_sigma_m > 0) t += normal(*noise_rng, 0.0, spec.noise_sigma_m);
      const Eigen::Vector3f p_c = (t * ray_c.normalized()).cast<float>();
      cloud.points.push_back(p_c);
      if (t_obj < t_table) out.object_cloud_camera.points.push_back(p_c);
    }
  out.object_cloud_camera.width = std::uint32_t(out.object_cloud_camera.points.size());
  out.frame.intrinsics = k;
  out.frame.T_world_camera = T_world_camera;
  const Eigen::Vector3d n_c = T_world_camera.linear().transpose() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d o_c = T_world_camera.inverse() * Eigen::Vector3d::Zero();
  out.table_plane_camera << n_c, -n_c.dot(o_c);
  return out;
}

ObjectFrame make_object_frame_with_points(ObjectFrameSpec spec, std::size_t object_points, Rng* noise_rng) {
  const ObjectFrame first = make_object_frame(spec);
  const std::size_t n = first.object_cloud_camera.size();
  if (n == 0 || object_points == 0) return make_object_frame(spec, noise_rng);
  const double scale = std::sqrt(double(object_points) / double(n));
  CameraIntrinsics& k = spec.intrinsics;
  k.fx_px *= scale;
  k.fy_px *= scale;
  k.width_px = std::uint32_t(std::ceil(k.width_px * scale));
  k.height_px = std::uint32_t(std::ceil(k.height_px * scale));
  k.cx_px = (k.width_px - 1) / 2.0;
  k.cy_px = (k.height_px - 1) / 2.0;
  return make_object_frame(spec, noise_rng);
}

}  // namespace graspbench

namespace graspbench {

GraspRequest make_grasp_request(const ObjectFrame& frame, const GripperModel* gripper) {
  GraspRequest r;
  r.object_cloud_camera = &frame.object_cloud_camera;
  r.T_world_camera = frame.frame.T_world_camera;
  r.gripper = gripper;
  r.table_plane_camera = frame.table_plane_camera;
  r.organized_cloud_camera = &frame.frame.cloud_camera;
  r.intrinsics = frame.frame.intrinsics;
  return r;
}

}  // namespace graspbench

namespace graspbench {

std::vector<Eigen::Vector3d> sample_surface_camera(const ObjectFrameSpec& spec, const ObjectFrame& frame, double spacing_m) {
  std::vector<Eigen::Vector3d> local;
  const auto steps = [&](double length) { return std::max(1, int(std::ceil(length / spacing_m))); };
  if (spec.shape == ObjectFrameSpec::Shape::box) {
    const Eigen::Vector3d h = 0.5 * spec.size_m;
    for (int axis = 0; axis < 3; ++axis) {
      const int i1 = (axis + 1) % 3, i2 = (axis + 2) % 3;
      const int n1 = steps(spec.size_m[i1]), n2 = steps(spec.size_m[i2]);
      for (double side : {-1.0, 1.0})
        for (int a = 0; a <= n1; ++a)
          for (int b = 0; b <= n2; ++b) {
            Eigen::Vector3d p;
            p[axis] = side * h[axis];
            p[i1] = -h[i1] + spec.size_m[i1] * a / n1;
            p[i2] = -h[i2] + spec.size_m[i2] * b / n2;
            local.push_back(p);
          }
    }
  } else if (spec.shape == ObjectFrameSpec::Shape::cylinder) {
    const double r = 0.5 * spec.size_m.x(), len = spec.size_m.z();
    const int na = steps(2 * M_PI * r), nz = steps(len), nr = steps(r);
    for (int a = 0; a < na; ++a) {
      const double t = 2 * M_PI * a / na;
      for (int k = 0; k <= nz; ++k) local.emplace_back(r * std::cos(t), r * std::sin(t), -0.5 * len + len * k / nz);
      for (int k = 0; k <= nr; ++k)
        for (double z : {-0.5 * len, 0.5 * len}) local.emplace_back(r * k / nr * std::cos(t), r * k / nr * std::sin(t), z);
    }
    if (spec.lying)
      for (auto& p : local) std::swap(p.x(), p.z());
  } else {
    const double r = 0.5 * spec.size_m.x();
    const int n = steps(M_PI * r);
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j < 2 * n; ++j) {
        const double th = M_PI * i / n, ph = M_PI * j / n;
        local.emplace_back(r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph), r * std::cos(th));
      }
  }
  const Eigen::Isometry3d T_camera_object = frame.frame.T_world_camera.inverse() * frame.T_world_object;
  for (auto& p : local) p = T_camera_object * p;
  return local;
}

}  // namespace graspbench

#include <graspbench/parallel_jaw.hpp>

namespace graspbench {

std::string parallel_grasp_fault(const Grasp& grasp, const ObjectFrame& frame,
                                 const std::vector<Eigen::Vector3d>& surface_camera, const GripperModel& g) {
  const Eigen::Isometry3d T_camera_grasp = frame.frame.T_world_camera.inverse() * grasp.T_world_grasp;
  const double opening = grasp.opening_width_m;
  if (int n = points_in_hand(surface_camera, T_camera_grasp, opening, g, -0.001); n > 0)
    return "the open hand holds " + std::to_string(n) + " surface points";
  Support table;
  table.up_camera = frame.table_plane_camera.head<3>();
  table.base_m = -frame.table_plane_camera[3];
  if (double h = hand_lowest_height(T_camera_grasp, opening, g, table); h < -1e-6)
    return "the open hand reaches " + std::to_string(-h) + " m below the table";
  const std::vector<HandBox> pads = open_hand_boxes(g, opening);
  HandBox between = pads[0];
  between.centre_G_m.y() = 0.0;
  between.half_size_m.y() = 0.5 * opening;
  const Eigen::Isometry3d T_grasp_camera = T_camera_grasp.inverse();
  for (const auto& p : surface_camera)
    if (between.contains(T_grasp_camera * p)) return "";
  return "nothing of the object between the pads";
}

std::string first_grasp_fault(const GraspResult& result, const ObjectFrameSpec& spec, const ObjectFrame& frame,
                              const GripperModel& gripper) {
  if (result.grasps.empty()) return "";
  const std::vector<Eigen::Vector3d> surface = sample_surface_camera(spec, frame, 0.003);
  for (std::size_t i = 0; i < result.grasps.size(); ++i)
    if (std::string fault = parallel_grasp_fault(result.grasps[i], frame, surface, gripper); !fault.empty())
      return "grasp " + std::to_string(i) + ": " + fault;
  return "";
}

ObjectFrameSpec random_box_spec(Rng& rng) {
  ObjectFrameSpec spec;
  const double x = 0.02 + 0.05 * uniform01(rng), y = 0.03 + 0.12 * uniform01(rng), z = 0.03 + 0.15 * uniform01(rng);
  spec.size_m = {x, y, z};
  spec.yaw_rad = 2 * M_PI * uniform01(rng);
  spec.azimuth_rad = 2 * M_PI * uniform01(rng);
  return spec;
}

std::string best_closing_fault(const GraspResult& result, const ObjectFrameSpec& spec, const ObjectFrame& frame,
                               const GripperModel& gripper, const Eigen::Vector3d& axis_object, Closing closing,
                               double tol_rad) {
  if (result.status != Status::ok || result.grasps.empty())
    return std::string("status ") + to_string(result.status) + ": " + result.message;
  const Grasp& best = result.grasps.front();
  const Eigen::Vector3d axis_world = (frame.T_world_object.linear() * axis_object).normalized();
  const double c = std::abs(best.closing_axis_world().dot(axis_world));
  const double angle_rad = closing == Closing::along ? std::acos(std::min(1.0, c)) : std::asin(std::min(1.0, c));
  if (angle_rad > tol_rad)
    return "the best grasp closes " + std::to_string(angle_rad * 180 / M_PI) + " deg off " +
           (closing == Closing::along ? "the axis" : "across the axis") + " (tolerance " +
           std::to_string(tol_rad * 180 / M_PI) + " deg)";
  return parallel_grasp_fault(best, frame, sample_surface_camera(spec, frame, 0.003), gripper);
}

}  // namespace graspbench
