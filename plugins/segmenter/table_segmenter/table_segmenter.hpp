#pragma once
// Paper Step 1: from a raw single-view cloud to the target object's points.
//   1. distance filter (camera range) and optional world-frame crop box;
//   2. voxel down-sampling (centroid per voxel);
//   3. RANSAC plane whose normal is within max_plane_tilt_rad of world up (the table);
//   4. voxels above the plane, grouped by Euclidean connectivity (cluster_tolerance_m);
//   5. the target cluster by a documented rule; its full-resolution points are returned.
// Everything random draws from the Rng passed in; no PCL, so it is fast to build and to run.

#include <graspbench/segmenter.hpp>

#include <memory>
#include <string>

namespace graspbench::table_segmenter {

/// The plugin's parameters; unit, range and meaning of each are declared once, in describe()
/// (plugin.cpp), and printed by `graspbench plugins table_segmenter`.
struct Config {
  double min_range_m = 0.2;
  double max_range_m = 2.0;
  std::vector<double> crop_min_world_m;  // empty: no crop box
  std::vector<double> crop_max_world_m;
  double voxel_leaf_m = 0.005;
  double plane_threshold_m = 0.008;
  int plane_iterations = 150;
  double max_plane_tilt_rad = 0.35;
  double min_height_m = 0.008;
  double max_height_m = 0.6;
  double cluster_tolerance_m = 0.012;
  int min_cluster_points = 50;
  std::string target = "largest";
  bool full_resolution = true;
};

/// Reusable scratch buffers (no allocation after the first frame of a given size).
struct Workspace;

class Segmenter {
 public:
  explicit Segmenter(Config config);
  ~Segmenter();
  Segmentation segment(const SensorFrame& frame, Rng& rng);
  const Config& config() const { return config_; }

 private:
  Config config_;
  std::unique_ptr<Workspace> ws_;
};

}  // namespace graspbench::table_segmenter
