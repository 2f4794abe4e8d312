// Plugin entry of gpd_geometric (docs/baselines.md); the algorithm is in gpd_geometric_core.
#include <gpd_geometric/gpd_geometric.hpp>

#include <graspbench/synthesizer_plugin.hpp>

namespace {

graspbench::PluginDescriptor make_descriptor() {
  return graspbench::synthesizer_descriptor<gpd_geometric::Config, &gpd_geometric::describe, &gpd_geometric::synthesize>(
      "gpd_geometric", "ten Pas and Platt 2015 / GPD geometric stage: sampled local frames, hand orientations x finger placements, antipodal labels; no classifier");
}

}  // namespace

GRASPBENCH_EXPORT_PLUGIN(make_descriptor)
