// Plugin entry of hough_edges (docs/baselines.md); the algorithm is in hough_edges_core.
#include <hough_edges/hough_edges.hpp>

#include <graspbench/synthesizer_plugin.hpp>

namespace {

graspbench::PluginDescriptor make_descriptor() {
  return graspbench::synthesizer_descriptor<hough_edges::Config, &hough_edges::describe, &hough_edges::synthesize>(
      "hough_edges", "Baumgartl and Henrich 2012: edges and Hough lines of the view, near-parallel edge pairs within the opening; top-down grasp");
}

}  // namespace

GRASPBENCH_EXPORT_PLUGIN(make_descriptor)
