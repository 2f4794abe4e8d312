// Plugin entry of shape_primitives (docs/baselines.md); the algorithm is in shape_primitives_core.
#include <shape_primitives/shape_primitives.hpp>

#include <graspbench/synthesizer_plugin.hpp>

namespace {

graspbench::PluginDescriptor make_descriptor() {
  return graspbench::synthesizer_descriptor<shape_primitives::Config, &shape_primitives::describe, &shape_primitives::synthesize>(
      "shape_primitives", "Eppner and Brock 2013: RANSAC box, cylinder, disk and sphere; the best-supported primitive picks the pre-grasp");
}

}  // namespace

GRASPBENCH_EXPORT_PLUGIN(make_descriptor)
