// Known geometry in, known answer out (docs/baselines.md): the parallel-jaw grasp contract
// (graspbench/grasp_contract.hpp) on primitives ray-cast on a table.
#include <grasp_rectangle/grasp_rectangle.hpp>

#include <graspbench/grasp_contract.hpp>

namespace {

using namespace graspbench;
using namespace graspbench::contract;

// The method's angular resolution: pad rows closing within contact_tolerance_m (+ one grid cell)
// of each other all touch, so faces within atan((tolerance + cell) / pad width) of parallel tie.
double resolution_rad(const GripperModel& g) {
  const grasp_rectangle::Config c;
  return std::atan((c.contact_tolerance_m + c.cell_m) / g.width_m);
}

// Openings are tried in 1 cm steps: certain when the narrow side leaves 2 cm, impossible when it
// exceeds the opening.
Expect rectangle_fits(const ObjectFrameSpec& spec, const GripperModel& g) {
  const double narrow_m = std::min(spec.size_m.x(), spec.size_m.y());
  if (narrow_m + 0.02 < g.max_opening_m) return Expect::ok;
  return narrow_m > g.max_opening_m ? Expect::no_result : Expect::either;
}

GraspContract grasp_rectangle_contract() {
  GraspContract c = function_contract(&grasp_rectangle::synthesize, grasp_rectangle::Config{},
                                      GRASPBENCH_SOURCE_DIR "/configs/grippers");
  c.max_approach_z = -0.999;  // straight down
  // Only rectangles across the 5 cm side have both jaws free at <= 8 cm.
  c.closes.push_back(narrow_box(resolution_rad, [](const Grasp& best, const ObjectFrameSpec& s, const ObjectFrame&,
                                                   const GripperModel& g) {
    EXPECT_LE(best.metrics.at("rectangle_opening_m"), 0.07 + 1e-9);  // the narrowest free 1 cm steps past 5 cm
    EXPECT_GT(best.metrics.at("contact_area_min_m2"), 0.0);
    expect_pads_between_table_and_top(best, s.size_m.z(), g);
  }));
  // Seen from high above, as the paper's eye-in-hand camera does: from the default 46 deg the far
  // 28 % of the radius is hidden, and a pad placed past the seen outline would land on it.
  Closes cylinder = lying_cylinder(resolution_rad);
  cylinder.spec.elevation_rad = 1.3;
  c.closes.push_back(cylinder);
  c.properties.push_back({"RandomBoxes", 20, [](Rng& rng, std::uint64_t) { return random_box_spec(rng); },
                          rectangle_fits});
  return c;
}

GRASPBENCH_GRASP_CONTRACT(GraspRectangle, grasp_rectangle_contract);

}  // namespace
