#pragma once
// pca_lei2017: Lei, Chen & Wisse 2017 (the seed's ref. 32), docs/baselines.md. Principal component
// analysis of the object cloud gives the approach axis (least variance, from the sensor's side)
// and the closing axis (the second axis, across the main one). The seed only names the method:
// every step here is an assumption, declared as a parameter and listed in docs/baselines.md.

#include <graspbench/grasp_synthesizer.hpp>
#include <graspbench/params.hpp>

namespace pca_lei2017 {

struct Config {
  double clearance_m = 0.01;          ///< finger clearance each side of the object
  double table_clearance_m = 0.005;   ///< the open hand stays this far above the support
  double bite_m = 0.03;               ///< finger tips go this far past the object's nearest point
  double min_bite_m = 0.01;           ///< tips at least this far past the nearest point, hand clear of the table
  double slide_step_m = 0.01;         ///< alternatives along the first axis, this far apart
  double max_approach_rise = 0.0;     ///< largest approach·up (0: horizontal; nothing from below)
  bool try_first_axis_closing = true; ///< also close along the first axis when it fits
  int max_grasps = 5;
};

/// The parameter bindings (params.hpp): name, unit, range and doc of every Config field.
void describe(graspbench::ParamVisitor& v, Config& c);
graspbench::GraspResult synthesize(const Config& config, const graspbench::GraspRequest& request, graspbench::Rng& rng);

}  // namespace pca_lei2017
