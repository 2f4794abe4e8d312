#pragma once
// top_down: the floor every grasp method must beat (docs/baselines.md). Approach straight down
// the table normal above the object's centroid, close across the narrowest horizontal extent.

#include <graspbench/grasp_synthesizer.hpp>
#include <graspbench/params.hpp>

namespace top_down {

struct Config {
  double angle_step_rad = 5.0 * M_PI / 180.0;  ///< closing directions tried in [0, pi)
  double clearance_m = 0.01;                   ///< finger clearance each side of the object
  double table_clearance_m = 0.005;            ///< finger tips stop this far above the support
  double bite_m = 0.04;                        ///< how far the finger tips go past the object's top
  double min_separation_rad = 20.0 * M_PI / 180.0;  ///< between the closing axes of returned grasps
  int max_grasps = 5;
};

/// The parameter bindings (params.hpp): name, unit, range and doc of every Config field.
void describe(graspbench::ParamVisitor& v, Config& c);
graspbench::GraspResult synthesize(const Config& config, const graspbench::GraspRequest& request, graspbench::Rng& rng);

}  // namespace top_down
