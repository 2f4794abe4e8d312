#pragma once
// grasp_rectangle: Lin, Wei & Fu 2014 (the seed's ref. 4), docs/baselines.md. Depth-gradient
// features of the object's depth image seen from above, oriented grasp rectangles over position x
// angle x opening, each scored by the contact area under both jaws; top approach.

#include <graspbench/grasp_synthesizer.hpp>
#include <graspbench/params.hpp>

namespace grasp_rectangle {

struct Config {
  double cell_m = 0.0025;             ///< top-view depth image cell
  double gradient_threshold = 1.0;    ///< |grad height| (m/m) above which a cell is an edge feature
  int position_stride_cells = 4;      ///< rectangle centres every this many cells (1 cm)
  int angles = 12;                    ///< rectangle orientations over [0, pi)
  double opening_step_m = 0.01;       ///< openings tried: step, 2 step, ... up to the gripper's maximum
  double table_clearance_m = 0.005;   ///< finger tips stop this far above the support
  double bite_m = 0.04;               ///< finger tips go this far below the object's top between the jaws
  double contact_tolerance_m = 0.003; ///< pad rows closing within this of the nearest are in contact
  double min_contact_width_fraction = 0.5;  ///< of each pad's width in contact
  double min_contact_area_m2 = 2e-5;  ///< smallest contact area accepted under each jaw (0.2 cm^2)
  double nms_distance_m = 0.01;       ///< returned rectangles differ by this much in centre ...
  double nms_angle_rad = 0.26;        ///< ... or in angle
  int max_grasps = 5;
};

/// The parameter bindings (params.hpp): name, unit, range and doc of every Config field.
void describe(graspbench::ParamVisitor& v, Config& c);
graspbench::GraspResult synthesize(const Config& config, const graspbench::GraspRequest& request, graspbench::Rng& rng);

}  // namespace grasp_rectangle
