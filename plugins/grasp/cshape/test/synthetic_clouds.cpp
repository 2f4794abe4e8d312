#include "synthetic_clouds.hpp"

#include <graspbench/rng.hpp>
#include <graspbench/gripper.hpp>

#include <cmath>
#include <limits>

namespace cshape::synthetic {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Ray o + t d (t > 0) against the primitive; returns the nearest t or inf.
double intersect(const Primitive& s, const Eigen::Vector3d& o_cam, const Eigen::Vector3d& d_cam) {
  const Eigen::Isometry3d T_shape_camera = s.T_camera_shape.inverse();
  const Eigen::Vector3d o = T_shape_camera * o_cam;
  const Eigen::Vector3d d = T_shape_camera.linear() * d_cam;
  double best = kInf;
  auto consider = [&](double t) { if (t > 1e-9 && t < best) best = t; };
  switch (s.kind) {
    case Primitive::sphere: {
      const double r = s.size.x();
      const double b = o.dot(d), c = o.squaredNorm() - r * r, disc = b * b - c;
      if (disc >= 0) { consider(-b - std::sqrt(disc)); consider(-b + std::sqrt(disc)); }
      break;
    }
    case Primitive::cylinder: {
      const double r = s.size.x(), h = s.size.y();
      const double a = d.x() * d.x() + d.y() * d.y();
      const double b = o.x() * d.x() + o.y() * d.y();
      const double c = o.x() * o.x() + o.y() * o.y() - r * r;
      if (a > 1e-15) {
        const double disc = b * b - a * c;
        if (disc >= 0) {
          for (double t : {(-b - std::sqrt(disc)) / a, (-b + std::sqrt(disc)) / a})
            if (std::abs(o.z() + t * d.z()) <= h) consider(t);
        }
      }
      if (std::abs(d.z()) > 1e-15) {
        for (double zc : {-h, h}) {
          const double t = (zc - o.z()) / d.z();
          const Eigen::Vector3d p = o + t * d;
          if (p.x() * p.x() + p.y() * p.y() <= r * r) consider(t);
        }
      }
      break;
    }
    case Primitive::box: {
      double t0 = -kInf, t1 = kInf;
      for (int i = 0; i < 3; ++i) {
        if (std::abs(d[i]) < 1e-15) {
          if (std::abs(o[i]) > s.size[i]) return kInf;
          continue;
        }
        double ta = (-s.size[i] - o[i]) / d[i], tb = (s.size[i] - o[i]) / d[i];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
      }
      if (t0 <= t1) { consider(t0); if (t0 <= 1e-9) consider(t1); }
      break;
    }
  }
  return best;
}

}  // namespace

graspbench::PointCloud render(const std::vector<Primitive>& shapes, const Camera& cam,
                              double noise_sigma_m, std::mt19937_64* rng) {
  graspbench::PointCloud cloud;
  cloud.frame = "camera";
  auto noise = [&](std::mt19937_64& r) { return graspbench::normal(r, 0.0, noise_sigma_m); };
  for (int v = 0; v < cam.height_px; ++v) {
    for (int u = 0; u < cam.width_px; ++u) {
      const Eigen::Vector3d d = Eigen::Vector3d((u - cam.cx_px) / cam.fx_px, (v - cam.cy_px) / cam.fy_px, 1.0).normalized();
      double t = kInf;
      for (const auto& s : shapes) t = std::min(t, intersect(s, Eigen::Vector3d::Zero(), d));
      if (!std::isfinite(t)) continue;
      if (noise_sigma_m > 0 && rng) t += noise(*rng);
      cloud.points.push_back((t * d).cast<float>());
    }
  }
  cloud.width = std::uint32_t(cloud.points.size());
  cloud.height = 1;
  return cloud;
}

graspbench::PointCloud render_with_points(const std::vector<Primitive>& shapes, std::size_t points,
                                          double noise_sigma_m, std::mt19937_64* rng) {
  Camera cam;
  const graspbench::PointCloud first = render(shapes, cam);
  if (first.points.empty() || points == 0) return first;
  const double scale = std::sqrt(double(points) / double(first.points.size()));
  cam.fx_px *= scale;
  cam.fy_px *= scale;
  // A wider image so the scaled view still holds the object.
  cam.width_px = int(std::ceil(cam.width_px * scale));
  cam.height_px = int(std::ceil(cam.height_px * scale));
  cam.cx_px = (cam.width_px - 1) / 2.0;
  cam.cy_px = (cam.height_px - 1) / 2.0;
  return render(shapes, cam, noise_sigma_m, rng);
}

Eigen::Isometry3d pose_with_z(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis.normalized()).toRotationMatrix();
  T.translation() = centre;
  return T;
}

namespace {
// Camera looking 20 degrees down at the object: the world's up in the camera frame (y down).
Eigen::Vector3d up_camera() {
  const double tilt = 20.0 * M_PI / 180.0;
  return Eigen::Vector3d(0.0, -std::cos(tilt), -std::sin(tilt));
}
}  // namespace

std::vector<Primitive> upright_cylinder(double radius_m, double height_m, double distance_m) {
  Primitive p;
  p.kind = Primitive::cylinder;
  p.size = Eigen::Vector3d(radius_m, 0.5 * height_m, 0.0);
  p.T_camera_shape = pose_with_z(Eigen::Vector3d(0, 0, distance_m), up_camera());
  return {p};
}

std::vector<Primitive> standing_box(const Eigen::Vector3d& size_m, double yaw_rad, double distance_m) {
  Primitive p;
  p.kind = Primitive::box;
  p.size = 0.5 * size_m;
  // Local z up; yaw about up.
  Eigen::Isometry3d T = pose_with_z(Eigen::Vector3d(0, 0, distance_m), up_camera());
  T.rotate(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()));
  p.T_camera_shape = T;
  return {p};
}

std::vector<Primitive> mug_like(double distance_m) {
  std::vector<Primitive> shapes = upright_cylinder(0.04, 0.10, distance_m);
  Primitive handle;
  handle.kind = Primitive::box;
  handle.size = Eigen::Vector3d(0.025, 0.006, 0.035);  // local: x out from the body, z up
  Eigen::Isometry3d T = pose_with_z(Eigen::Vector3d(0, 0, distance_m), up_camera());
  T.rotate(Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitZ()));
  T.translate(Eigen::Vector3d(0.055, 0.0, 0.0));
  handle.T_camera_shape = T;
  shapes.push_back(handle);
  return shapes;
}

CShapeDims test_dims() {
  CShapeDims d;
  d.r1_m = 0.05;
  d.r2_m = 0.08;
  d.width_m = 0.04;
  return d;
}

graspbench::GripperModel test_gripper() {
  graspbench::GripperModel g;
  g.name = "test_cshape";
  g.type = graspbench::GripperType::under_actuated;
  const CShapeDims d = test_dims();
  g.width_m = d.width_m;
  g.max_opening_m = 2.0 * d.r1_m;
  g.proximal_length_m = 0.055;
  g.distal_length_m = 0.045;
  g.palm_offset_m = 0.055;
  graspbench::set_plugin_section(&g, "cshape",
                                 "{r1_m: " + std::to_string(d.r1_m) + ", r2_m: " + std::to_string(d.r2_m) + "}");
  return g;
}

Model test_model(const CShapeConfig& config) {
  Model m;
  m.config = config;
  const CShapeDims d = test_dims();
  m.dims = {d.r1_m, d.r2_m, d.width_m};
  return m;
}

graspbench::GraspResult run(const graspbench::PointCloud& cloud, const CShapeConfig& config, std::uint64_t seed,
                            const Eigen::Isometry3d& T_world_camera) {
  Model model = test_model(config);
  Workspace ws;
  const graspbench::GripperModel gripper = test_gripper();
  graspbench::GraspRequest req;
  req.object_cloud_camera = &cloud;
  req.gripper = &gripper;
  req.T_world_camera = T_world_camera;
  graspbench::Rng rng(seed);
  return synthesize(model, ws, req, rng);
}

}  // namespace cshape::synthetic
