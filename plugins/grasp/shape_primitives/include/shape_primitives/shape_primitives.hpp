#pragma once
// shape_primitives: Eppner & Brock 2013 (the seed's ref. 3), docs/baselines.md. RANSAC fits of a
// box, a cylinder, a disk (a short cylinder) and a sphere to the object cloud; the best-supported
// primitive chooses the pre-grasp (the table as a constraint for boxes, disks and lying cylinders).

#include <graspbench/grasp_synthesizer.hpp>
#include <graspbench/params.hpp>

namespace shape_primitives {

enum class Primitive { box = 0, cylinder = 1, disk = 2, sphere = 3 };
const char* to_string(Primitive p);

struct Config {
  double voxel_leaf_m = 0.005;         ///< down-sampling before fitting
  int normal_neighbours = 12;          ///< k of the PCA normals
  int ransac_iterations = 300;         ///< minimal samples drawn per model
  double distance_threshold_m = 0.004; ///< inlier distance to a primitive's surface
  double normal_threshold_rad = 0.5;   ///< inlier normal deviation (cylinder, sphere)
  double min_radius_m = 0.01;
  double max_radius_m = 0.15;
  double disk_ratio = 0.5;             ///< a cylinder shorter than this x its diameter is a disk
  double min_support = 0.3;            ///< smallest inlier fraction a primitive needs
  double clearance_m = 0.01;           ///< finger clearance each side
  double table_clearance_m = 0.005;    ///< the hand stays this far above the support
};

/// The parameter bindings (params.hpp): name, unit, range and doc of every Config field.
void describe(graspbench::ParamVisitor& v, Config& c);
graspbench::GraspResult synthesize(const Config& config, const graspbench::GraspRequest& request, graspbench::Rng& rng);

}  // namespace shape_primitives
