// Plugin entry of table_segmenter: declaration of its parameters and the adapter to the interface.
#include "table_segmenter.hpp"

#include <graspbench/error.hpp>

namespace graspbench::table_segmenter {
namespace {

class Plugin final : public graspbench::Segmenter {
 public:
  explicit Plugin(Config config) : segmenter_(std::move(config)) {}
  Segmentation segment(const SensorFrame& frame, Rng& rng) override {
    try {
      return segmenter_.segment(frame, rng);
    } catch (const std::exception& e) {
      Segmentation s;
      s.status = Status::error;
      s.message = e.what();
      return s;
    }
  }

 private:
  table_segmenter::Segmenter segmenter_;
};

void describe(ParamVisitor& v, Config& c) {
  v.real("min_range_m", c.min_range_m, "m", 0.0, 20.0, "Drop points nearer than this along the camera axis.");
  v.real("max_range_m", c.max_range_m, "m", 0.01, 20.0, "Drop points farther than this (out of the arm's reach).");
  v.list("crop_min_world_m", c.crop_min_world_m, "m",
         "Optional world-frame crop box lower corner [x, y, z]; empty = no box.");
  v.list("crop_max_world_m", c.crop_max_world_m, "m", "Optional world-frame crop box upper corner [x, y, z].");
  v.real("voxel_leaf_m", c.voxel_leaf_m, "m", 0.0, 0.1, "Voxel down-sampling leaf (0 = off).");
  v.real("plane_threshold_m", c.plane_threshold_m, "m", 1e-4, 0.1, "RANSAC inlier distance to the table plane.");
  v.integer("plane_iterations", c.plane_iterations, 1, 100000, "RANSAC hypotheses drawn.");
  v.real("max_plane_tilt_rad", c.max_plane_tilt_rad, "rad", 0.0, 1.57,
         "The table normal must be within this angle of world +z.");
  v.real("min_height_m", c.min_height_m, "m", 0.0, 1.0, "Object points lie at least this far above the plane.");
  v.real("max_height_m", c.max_height_m, "m", 0.001, 5.0, "Object points lie at most this far above the plane.");
  v.real("cluster_tolerance_m", c.cluster_tolerance_m, "m", 1e-4, 0.5, "Voxels closer than this join one cluster.");
  v.integer("min_cluster_points", c.min_cluster_points, 1, 1e9,
            "Smaller clusters are noise (full-resolution points).");
  v.text("target", c.target, {"largest", "nearest", "central"},
         "Which cluster is the object: most points, nearest centroid to the camera, or closest to the optical axis.");
  v.boolean("full_resolution", c.full_resolution,
            "Return the target's original points (true) or its voxel centroids.");
}

graspbench::Plugin* create(const ParamSet& p) {
  Config c = read_config(describe, p);
  if (c.crop_min_world_m.size() != c.crop_max_world_m.size() ||
      (c.crop_min_world_m.size() != 0 && c.crop_min_world_m.size() != 3)) {
    throw Error("crop_min_world_m and crop_max_world_m must both be empty or both [x, y, z]");
  }
  if (c.min_range_m >= c.max_range_m) throw Error("min_range_m must be below max_range_m");
  return new Plugin(std::move(c));
}

PluginDescriptor make_descriptor() {
  return describe_plugin(
      PluginKind::segmenter, "table_segmenter",
      "Paper Step 1: range crop, voxel down-sampling, RANSAC table plane, Euclidean clusters, target cluster",
      describe, &create);
}

}  // namespace
}  // namespace graspbench::table_segmenter

GRASPBENCH_EXPORT_PLUGIN(graspbench::table_segmenter::make_descriptor)
