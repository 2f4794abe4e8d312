#pragma once
/// \file synthetic.hpp
/// Analytic single-view frames for tests, benchmarks and the conformance suite: exact geometry,
/// no noise, so expected answers can be computed by hand.

#include <graspbench/grasp_synthesizer.hpp>
#include <graspbench/rng.hpp>

namespace graspbench {

struct TableFrameSpec {
  CameraIntrinsics intrinsics;                 ///< image size and focal lengths
  double table_distance_m = 0.8;               ///< camera looks straight down at the table
  Eigen::Vector3d box_size_m{0.06, 0.06, 0.06};  ///< box standing on the table under the camera
  Eigen::Vector2d box_centre_m{0.0, 0.0};      ///< box centre on the table, in camera x/y
  double table_half_width_m = 0.5;             ///< table extent along camera x (beyond: no return)
};

/// An organized frame of a camera looking straight down (camera +z = world -z) at a table with
/// a box on it: box top and the box sides the camera sees, the table elsewhere, NaN beyond the
/// table and in the 4x4 top-left corner. T_world_camera puts the table top at world z = 0.
SensorFrame make_table_frame(const TableFrameSpec& spec);

/// One primitive resting on a table (top at world z = 0, world +z up) at the world origin, seen
/// by a pinhole camera from `elevation_rad` above the horizontal, `distance_m` from the object's
/// centre, looking at that centre from azimuth `azimuth_rad` (0: from world -x).
struct ObjectFrameSpec {
  enum class Shape { box, cylinder, sphere };
  Shape shape = Shape::box;
  /// box: full edges along the object's x, y, z; cylinder: (diameter, -, length); sphere: (diameter, -, -).
  Eigen::Vector3d size_m{0.05, 0.08, 0.12};
  bool lying = false;     ///< cylinder only: axis along the object's x (horizontal), not z
  double yaw_rad = 0.0;   ///< object about world z
  CameraIntrinsics intrinsics;
  double distance_m = 0.7;
  double elevation_rad = 0.8;
  double azimuth_rad = 0.0;
  double noise_sigma_m = 0.0;     ///< Gaussian depth noise along the ray (needs an Rng)
  double table_half_size_m = 0.4; ///< square table; no return beyond it
};

struct ObjectFrame {
  SensorFrame frame;                ///< organized, with intrinsics and T_world_camera
  PointCloud object_cloud_camera;   ///< the object's points only (exact segmentation), unorganized
  Eigen::Vector4d table_plane_camera = Eigen::Vector4d::Zero();  ///< n·p + d = 0, n towards the camera
  Eigen::Isometry3d T_world_object = Eigen::Isometry3d::Identity();  ///< primitive's centre
};

/// Ray-casts the spec (exact geometry; noise only when `noise_rng` is given and sigma > 0).
ObjectFrame make_object_frame(const ObjectFrameSpec& spec, Rng* noise_rng = nullptr);
/// The same with focal lengths and image size scaled so the object has about `object_points` points.
ObjectFrame make_object_frame_with_points(ObjectFrameSpec spec, std::size_t object_points, Rng* noise_rng = nullptr);
/// Points on the whole surface of the spec's primitive (seen and unseen), about `spacing_m` apart,
/// in the camera frame of `frame`: what a hand must not pass through.
std::vector<Eigen::Vector3d> sample_surface_camera(const ObjectFrameSpec& spec, const ObjectFrame& frame, double spacing_m);
/// What is physically wrong with a parallel-jaw `grasp` (world frame) on the true object whose
/// surface is `surface_camera` (sample_surface_camera): "" when the open hand (shrunk by 1 mm)
/// holds no surface point, stays above the table, and its closing region (between the pads)
/// holds some of the object; else the first fault found.
std::string parallel_grasp_fault(const Grasp& grasp, const ObjectFrame& frame,
                                 const std::vector<Eigen::Vector3d>& surface_camera, const GripperModel& gripper);
/// A synthesiser request on `frame` as the runner builds it (object cloud, table plane, organized
/// frame and intrinsics, T_world_camera); `frame` and `gripper` must outlive it.
GraspRequest make_grasp_request(const ObjectFrame& frame, const GripperModel* gripper);

/// A box spec: full edges `size_m` along the object's x, y, z, yawed, seen from `azimuth_rad`.
inline ObjectFrameSpec box_spec(const Eigen::Vector3d& size_m, double yaw_rad, double azimuth_rad = 0.0) {
  ObjectFrameSpec s;
  s.shape = ObjectFrameSpec::Shape::box;
  s.size_m = size_m;
  s.yaw_rad = yaw_rad;
  s.azimuth_rad = azimuth_rad;
  return s;
}
/// A cylinder spec of `diameter_m` and `length_m`, upright or lying (axis along the object's x).
inline ObjectFrameSpec cylinder_spec(double diameter_m, double length_m, bool lying, double yaw_rad = 0.0) {
  ObjectFrameSpec s;
  s.shape = ObjectFrameSpec::Shape::cylinder;
  s.size_m = {diameter_m, 0.0, length_m};
  s.lying = lying;
  s.yaw_rad = yaw_rad;
  return s;
}

/// Runs a synthesiser function on `frame` as the runner would call it (make_grasp_request), its
/// Rng seeded with `seed`: what the plugins' known-geometry and property tests share.
template <class Config>
GraspResult synthesize_on(GraspResult (*synthesize)(const Config&, const GraspRequest&, Rng&), const Config& config,
                          const ObjectFrame& frame, const GripperModel& gripper, std::uint64_t seed = 1) {
  const GraspRequest request = make_grasp_request(frame, &gripper);
  Rng rng(seed);
  return synthesize(config, request, rng);
}

/// parallel_grasp_fault of every grasp of `result` on the true primitive of `spec` (surface
/// sampled every 3 mm): "" when none has a fault, else "grasp i: fault" of the first.
std::string first_grasp_fault(const GraspResult& result, const ObjectFrameSpec& spec, const ObjectFrame& frame,
                              const GripperModel& gripper);

/// The property tests' random box: edges x in [2, 7] cm, y in [3, 15] cm, z in [3, 18] cm, yaw
/// and view azimuth uniform in [0, 2 pi), drawn in that order with uniform01.
ObjectFrameSpec random_box_spec(Rng& rng);

/// How the best grasp's closing axis must lie relative to an axis of the object.
enum class Closing { along, across };
/// "" when `result` is ok and its best grasp closes `closing` the object-frame axis `axis_object`
/// (a box's narrow edge, a cylinder's axis) within `tol_rad` and has no parallel_grasp_fault on
/// the true primitive of `spec`; else what is wrong.
std::string best_closing_fault(const GraspResult& result, const ObjectFrameSpec& spec, const ObjectFrame& frame,
                               const GripperModel& gripper, const Eigen::Vector3d& axis_object, Closing closing,
                               double tol_rad);

}  // namespace graspbench
