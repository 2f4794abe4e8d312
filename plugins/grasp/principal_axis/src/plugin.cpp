// Plugin entry of principal_axis (docs/baselines.md); the algorithm is in principal_axis_core.
#include <principal_axis/principal_axis.hpp>

#include <graspbench/synthesizer_plugin.hpp>

namespace {

graspbench::PluginDescriptor make_descriptor() {
  return graspbench::synthesizer_descriptor<principal_axis::Config, &principal_axis::describe, &principal_axis::synthesize>(
      "principal_axis", "Suzuki and Oka 2016: depth-image object region, centroid and principal axis; top-down grasp across the axis");
}

}  // namespace

GRASPBENCH_EXPORT_PLUGIN(make_descriptor)
