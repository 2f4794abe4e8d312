// Plugin entry of grasp_rectangle (docs/baselines.md); the algorithm is in grasp_rectangle_core.
#include <grasp_rectangle/grasp_rectangle.hpp>

#include <graspbench/synthesizer_plugin.hpp>

namespace {

graspbench::PluginDescriptor make_descriptor() {
  return graspbench::synthesizer_descriptor<grasp_rectangle::Config, &grasp_rectangle::describe, &grasp_rectangle::synthesize>(
      "grasp_rectangle", "Lin, Wei and Fu 2014: depth-gradient features, oriented grasp rectangles scored by contact area under both jaws; top approach");
}

}  // namespace

GRASPBENCH_EXPORT_PLUGIN(make_descriptor)
