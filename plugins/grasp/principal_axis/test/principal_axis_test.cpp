// Known geometry in, known answer out (docs/baselines.md): the parallel-jaw grasp contract
// (graspbench/grasp_contract.hpp) on primitives ray-cast on a table.
#include <principal_axis/principal_axis.hpp>

#include <graspbench/grasp_contract.hpp>

namespace {

using namespace graspbench;
using namespace graspbench::contract;

// Across the minor axis: certain when even the long side fits, impossible when the short one does
// not (4 mm margins for the cell grid).
Expect fits_across_minor_axis(const ObjectFrameSpec& spec, const GripperModel& g) {
  const double c2 = 2 * principal_axis::Config{}.clearance_m;
  if (std::max(spec.size_m.x(), spec.size_m.y()) + c2 < g.max_opening_m - 0.004) return Expect::ok;
  if (std::min(spec.size_m.x(), spec.size_m.y()) + c2 > g.max_opening_m + 0.004) return Expect::no_result;
  return Expect::either;
}

GraspContract principal_axis_contract() {
  GraspContract c = function_contract(&principal_axis::synthesize, principal_axis::Config{},
                                      GRASPBENCH_SOURCE_DIR "/configs/grippers");
  c.max_approach_z = -0.999;  // straight down
  // The box's top-view principal axis is its 12 cm side, so the jaw closes across the 5 cm one.
  c.closes.push_back(narrow_box(within_deg(3.0), [](const Grasp& best, const ObjectFrameSpec& s, const ObjectFrame&,
                                                    const GripperModel& g) {
    EXPECT_NEAR(best.metrics.at("object_width_m"), 0.05, 0.005);
    EXPECT_NEAR(best.metrics.at("axis_offset_m"), 0.0, 1e-12);  // the paper's grasp: at the centroid
    expect_pads_between_table_and_top(best, s.size_m.z(), g);
  }));
  c.closes.push_back(lying_cylinder(within_deg(5.0)));
  c.properties.push_back({"RandomBoxes", 20, [](Rng& rng, std::uint64_t) { return random_box_spec(rng); },
                          fits_across_minor_axis});
  return c;
}

GRASPBENCH_GRASP_CONTRACT(PrincipalAxis, principal_axis_contract);

}  // namespace
