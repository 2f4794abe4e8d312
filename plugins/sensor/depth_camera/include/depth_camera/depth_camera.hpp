#pragma once
/// \file depth_camera.hpp
/// A simulated single-view depth camera (structured-light, Xtion Pro Live-like): a z-buffer
/// rasteriser renders the scene's triangles from one camera, then a seeded noise model turns
/// ideal depths into sensor-like ones. See docs/depth_camera.md.

#include <graspbench/plugin.hpp>
#include <graspbench/sensor.hpp>
#include <graspbench/types.hpp>

#include <vector>

namespace graspbench::depth_camera {

/// Noise model of a structured-light depth sensor. Defaults: Xtion Pro Live / Kinect v1 values.
/// The noise parameters; unit, range and source of each are declared once, in describe()
/// (src/depth_camera.cpp), and printed by `graspbench plugins depth_camera`.
struct NoiseModel {
  bool enabled = true;
  double sigma_a_m = 1.0e-3;
  double sigma_b_per_m = 1.1e-3;
  double baseline_m = 0.075;
  double disparity_step_px = 0.125;
  double grazing_start_rad = 70.0 * M_PI / 180.0;
  double grazing_max_rad = 85.0 * M_PI / 180.0;
  double dropout_probability = 0.0;
};

/// Per-camera scratch buffers, reused across captures so a capture allocates only its output.
struct Workspace {
  std::vector<float> depth_m;              ///< z-buffer, +inf where nothing was drawn
  std::vector<int> triangle;               ///< index into normals_camera, -1 where nothing was drawn
  std::vector<Eigen::Vector3f> normals_camera;  ///< unit normal of every drawn triangle
  std::vector<Eigen::Vector3d> vertices_camera;
};

/// Counts of one render.
struct RenderStats {
  std::size_t triangles_in = 0;           ///< opaque triangles handed to the rasteriser
  std::size_t triangles_transparent = 0;  ///< skipped: transparent to depth
  std::size_t pixels_hit = 0;             ///< pixels with a surface (before range and noise)
  std::size_t points_valid = 0;           ///< finite points in the output
  std::size_t dropped_grazing = 0;
  std::size_t dropped_range = 0;
  std::size_t dropped_random = 0;
};

/// Ideal depth of every pixel: the z-buffer of `scene` seen from `camera` (optical frame).
/// Fills ws.depth_m and ws.triangle; transparent parts neither show nor occlude.
void rasterize(const Scene& scene, const CameraView& camera, Workspace& ws, RenderStats* stats);

/// Renders scene->cameras[camera_index] into an organized cloud in the camera frame, with noise
/// drawn from `rng` in row-major pixel order (same seed, same scene: same cloud bit for bit).
SensorFrame render(const Scene& scene, int camera_index, const NoiseModel& noise, Rng& rng, Workspace& ws);

/// The sensor plugin's declared parameters and their reading.
std::vector<ParamSpec> param_specs();
NoiseModel noise_from_params(const ParamSet& params);

}  // namespace graspbench::depth_camera
