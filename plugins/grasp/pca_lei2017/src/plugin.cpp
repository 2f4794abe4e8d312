// Plugin entry of pca_lei2017 (docs/baselines.md); the algorithm is in pca_lei2017_core.
#include <pca_lei2017/pca_lei2017.hpp>

#include <graspbench/synthesizer_plugin.hpp>

namespace {

graspbench::PluginDescriptor make_descriptor() {
  return graspbench::synthesizer_descriptor<pca_lei2017::Config, &pca_lei2017::describe, &pca_lei2017::synthesize>(
      "pca_lei2017", "Lei, Chen and Wisse 2017: PCA of the object cloud; approach along the third axis from the sensor side, close along the second");
}

}  // namespace

GRASPBENCH_EXPORT_PLUGIN(make_descriptor)
