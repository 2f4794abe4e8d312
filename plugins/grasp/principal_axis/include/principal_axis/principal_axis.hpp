#pragma once
// principal_axis: Suzuki & Oka 2016 (the seed's ref. 5), docs/baselines.md. The object region of
// the depth image, its centroid and principal axis; close across the axis at the centroid from above.

#include <graspbench/grasp_synthesizer.hpp>
#include <graspbench/params.hpp>

namespace principal_axis {

struct Config {
  double cell_m = 0.003;             ///< table-plane grid cell the region is measured on
  double clearance_m = 0.01;         ///< finger clearance each side of the object
  double table_clearance_m = 0.005;  ///< finger tips stop this far above the support
  double bite_m = 0.04;              ///< finger tips go this far below the object's top
  double slide_step_m = 0.01;        ///< alternatives along the principal axis, this far apart
  double min_height_m = 0.005;       ///< region pixels lower than this above the support are the table
  int max_grasps = 5;                ///< the centroid grasp and the nearest alternatives
};

/// The parameter bindings (params.hpp): name, unit, range and doc of every Config field.
void describe(graspbench::ParamVisitor& v, Config& c);
graspbench::GraspResult synthesize(const Config& config, const graspbench::GraspRequest& request, graspbench::Rng& rng);

}  // namespace principal_axis
