// Known geometry in, known answer out (docs/baselines.md): the parallel-jaw grasp contract
// (graspbench/grasp_contract.hpp) on primitives ray-cast on a table.
#include <hough_edges/hough_edges.hpp>

#include <graspbench/grasp_contract.hpp>

namespace {

using namespace graspbench;
using namespace graspbench::contract;

// No edge pair fits when the narrow side plus both clearances exceeds the opening (2 mm margin);
// the outline shows a parallel pair in most views of a box with 3 cm to spare.
Expect edge_pair_fits(const ObjectFrameSpec& spec, const GripperModel& g) {
  const double narrow_m = std::min(spec.size_m.x(), spec.size_m.y());
  if (narrow_m + 2 * hough_edges::Config{}.clearance_m > g.max_opening_m + 0.002) return Expect::no_result;
  return narrow_m + 0.03 < g.max_opening_m ? Expect::mostly_ok : Expect::either;
}

GraspContract hough_edges_contract() {
  GraspContract c = function_contract(&hough_edges::synthesize, hough_edges::Config{},
                                      GRASPBENCH_SOURCE_DIR "/configs/grippers");
  c.max_approach_z = -0.999;  // straight down
  // The box outline's parallel edges are 5 cm and 12 cm apart; only the first pair fits.
  c.closes.push_back(narrow_box(within_deg(5.0), [](const Grasp& best, const ObjectFrameSpec& s, const ObjectFrame&,
                                                    const GripperModel& g) {
    EXPECT_NEAR(best.metrics.at("edge_distance_m"), 0.05, 0.004);
    expect_pads_between_table_and_top(best, s.size_m.z(), g);
  }));
  Closes cylinder = lying_cylinder(within_deg(5.0));
  cylinder.spec.elevation_rad = 1.3;  // from high above: the two outline generators are a diameter apart on the table
  c.closes.push_back(cylinder);
  c.properties.push_back({"RandomBoxes", 20, [](Rng& rng, std::uint64_t) { return random_box_spec(rng); },
                          edge_pair_fits, 0.5});
  return c;
}

GRASPBENCH_GRASP_CONTRACT(HoughEdges, hough_edges_contract);

}  // namespace
