// Known geometry in, known answer out (docs/baselines.md): the parallel-jaw grasp contract
// (graspbench/grasp_contract.hpp) on primitives ray-cast on a table.
#include <top_down/top_down.hpp>

#include <graspbench/grasp_contract.hpp>

namespace {

using namespace graspbench;
using namespace graspbench::contract;

// Only the opening limits a top-down grasp across the narrowest horizontal extent, tried every
// 5 deg: it fits when that extent plus both clearances does, too close to call within 4 mm.
Expect fits_across_narrow_side(const ObjectFrameSpec& spec, const GripperModel& g) {
  const double need_m = std::min(spec.size_m.x(), spec.size_m.y()) + 2 * top_down::Config{}.clearance_m;
  if (std::abs(need_m - g.max_opening_m) < 0.004) return Expect::either;
  return need_m <= g.max_opening_m ? Expect::ok : Expect::no_result;
}

GraspContract top_down_contract() {
  GraspContract c = function_contract(&top_down::synthesize, top_down::Config{},
                                      GRASPBENCH_SOURCE_DIR "/configs/grippers");
  c.max_approach_z = -0.999;  // straight down
  // The only horizontal direction an 8 cm jaw can close along is across the 5 cm side.
  c.closes.push_back(narrow_box(within_deg(3.0), [](const Grasp& best, const ObjectFrameSpec& s, const ObjectFrame&,
                                                    const GripperModel& g) {
    EXPECT_NEAR(best.metrics.at("object_width_m"), 0.05, 0.003);
    expect_pads_between_table_and_top(best, s.size_m.z(), g);
  }));
  c.closes.push_back(lying_cylinder(within_deg(5.0)));
  c.properties.push_back({"RandomBoxes", 20, [](Rng& rng, std::uint64_t) { return random_box_spec(rng); },
                          fits_across_narrow_side});
  return c;
}

GRASPBENCH_GRASP_CONTRACT(TopDown, top_down_contract);

// The same contract through the built plugin library: the adapter, the declared defaults, the
// registry's load, as a plugin author's CI would run it (docs/writing_plugins.md).
GraspContract top_down_plugin_contract() {
  GraspContract c = top_down_contract();
  c.run = plugin_run(GRASPBENCH_BINARY_DIR "/plugins/libgraspbench_top_down.so");
  return c;
}

GRASPBENCH_GRASP_CONTRACT(TopDownPlugin, top_down_plugin_contract);

}  // namespace
