#pragma once
// Analytic single-view clouds for tests and benchmarks: primitives ray-cast from a pinhole camera
// at the origin of the camera frame (+z forward, +x right, +y down), one point per pixel hit.

#include <cshape/geometry.hpp>
#include <cshape/synthesizer.hpp>

#include <graspbench/types.hpp>

#include <random>
#include <vector>

namespace cshape::synthetic {

/// One solid primitive, posed in the camera frame.
struct Primitive {
  enum Kind { cylinder, box, sphere } kind = cylinder;
  Eigen::Isometry3d T_camera_shape = Eigen::Isometry3d::Identity();
  /// cylinder: (radius, half length along local z, -); box: half extents; sphere: (radius, -, -).
  Eigen::Vector3d size{0.03, 0.08, 0.0};
};

struct Camera {
  double fx_px = 570.3, fy_px = 570.3, cx_px = 319.5, cy_px = 239.5;
  int width_px = 640, height_px = 480;
};

/// Ray-casts the union of `shapes` (nearest hit per pixel). Gaussian depth noise of
/// `noise_sigma_m` along the ray when > 0 (drawn from `rng`).
graspbench::PointCloud render(const std::vector<Primitive>& shapes, const Camera& camera = {},
                              double noise_sigma_m = 0.0, std::mt19937_64* rng = nullptr);

/// Renders with the focal length scaled so the cloud has about `points` points.
graspbench::PointCloud render_with_points(const std::vector<Primitive>& shapes, std::size_t points,
                                          double noise_sigma_m = 0.0, std::mt19937_64* rng = nullptr);

/// A pose whose local z axis is `axis_camera`, centred at `centre_camera`.
Eigen::Isometry3d pose_with_z(const Eigen::Vector3d& centre_camera, const Eigen::Vector3d& axis_camera);

/// Scenes used by tests and benchmarks: an upright cylinder, a box, a mug-like union
/// (cylinder + handle box), seen from a camera looking slightly down at `distance_m`.
std::vector<Primitive> upright_cylinder(double radius_m, double height_m, double distance_m);
std::vector<Primitive> standing_box(const Eigen::Vector3d& size_m, double yaw_rad, double distance_m);
std::vector<Primitive> mug_like(double distance_m);

/// The C-shape of the Lacquey Fetch (configs/grippers/lacquey_fetch.yaml): r1, r2, w.
CShapeDims test_dims();
/// A typical gripper with that C-shape in its `plugins.cshape` section (Lacquey Fetch-like
/// numbers of configs/grippers; palm size left at GripperModel's default).
graspbench::GripperModel test_gripper();
/// The synthesiser's model of `config` with the test C-shape (test_dims).
Model test_model(const CShapeConfig& config = {});
/// Steps 2-8 on `cloud` as the plugin runs them, with test_gripper() and test_model(config), the
/// Rng seeded with `seed`.
graspbench::GraspResult run(const graspbench::PointCloud& cloud, const CShapeConfig& config, std::uint64_t seed,
                            const Eigen::Isometry3d& T_world_camera = Eigen::Isometry3d::Identity());

}  // namespace cshape::synthetic
