#pragma once
// gpd_geometric: the geometric stage of ten Pas & Platt's grasp pose detection (the seed's ref. 6)
// as GPD implements it, docs/baselines.md: seeded samples, local frames from the neighbours'
// normals, hand orientations x finger placements, collision-free hands whose closing region holds
// points pushed in as deep as they go, antipodal labels from a friction cone. No learned
// classifier: hands are ranked by the antipodal label and the closing region's support.

#include <graspbench/grasp_synthesizer.hpp>
#include <graspbench/params.hpp>

namespace gpd_geometric {

/// Hand geometry under GPD's names; 0 = from the gripper file (see resolve()).
struct Config {
  double finger_width = 0.0;          ///< [m] finger thickness along the closing axis (gripper: thickness_m)
  double hand_outer_diameter = 0.0;   ///< [m] across both fingers (gripper: max_opening + 2 thickness)
  double hand_depth = 0.0;            ///< [m] finger length along the approach (gripper: depth_m)
  double hand_height = 0.0;           ///< [m] finger extent along the hand axis (gripper: pad width_m)
  double init_bite = 0.01;            ///< [m] GPD's default: fingers start this far past the nearest point
  int num_samples = 30;               ///< GPD's default
  int num_orientations = 8;           ///< GPD's default: over [-90, 90] deg about the curvature axis
  int num_finger_placements = 10;     ///< GPD's default
  double friction_coeff = 20.0;       ///< [deg] GPD's friction cone half-angle
  int min_viable = 6;                 ///< GPD's: points each side for an antipodal label
  double voxel_size = 0.003;          ///< [m] GPD's voxel grid
  double nn_radius = 0.01;            ///< [m] GPD's neighbourhood for the local frame
  int normal_neighbours = 20;         ///< k of the PCA normals (GPD: a 3 cm radius; see docs)
  double extremal_thresh = 0.003;     ///< [m] contact band at each side of the closing region
  double table_clearance_m = 0.005;   ///< the hand stays this far above the support
  int min_antipodal_label = 1;        ///< hands labelled lower are dropped (no classifier: see docs)
  int max_grasps = 10;
};

/// The parameter bindings (params.hpp): name, unit, range and doc of every Config field.
void describe(graspbench::ParamVisitor& v, Config& c);
graspbench::GraspResult synthesize(const Config& config, const graspbench::GraspRequest& request, graspbench::Rng& rng);

}  // namespace gpd_geometric
