// Plugin entry of top_down (docs/baselines.md); the algorithm is in top_down_core.
#include <top_down/top_down.hpp>

#include <graspbench/synthesizer_plugin.hpp>

namespace {

graspbench::PluginDescriptor make_descriptor() {
  return graspbench::synthesizer_descriptor<top_down::Config, &top_down::describe, &top_down::synthesize>(
      "top_down", "Floor baseline: top-down above the centroid, closing across the narrowest horizontal extent");
}

}  // namespace

GRASPBENCH_EXPORT_PLUGIN(make_descriptor)
