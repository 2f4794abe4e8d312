// Known geometry in, known answer out (docs/baselines.md): the parallel-jaw grasp contract
// (graspbench/grasp_contract.hpp) on primitives ray-cast on a table.
#include <shape_primitives/shape_primitives.hpp>

#include <graspbench/grasp_contract.hpp>

namespace {

using namespace graspbench;
using namespace graspbench::contract;

double primitive(const Grasp& g) { return g.metrics.at("primitive"); }

GraspContract shape_primitives_contract() {
  GraspContract c = function_contract(&shape_primitives::synthesize, shape_primitives::Config{},
                                      GRASPBENCH_SOURCE_DIR "/configs/grippers");
  c.refusals = {{"robotiq_2f85", "", ObjectFrameSpec{}}};
  ObjectFrameSpec wide_cylinder;
  wide_cylinder.shape = ObjectFrameSpec::Shape::cylinder;
  wide_cylinder.size_m = {0.10, 0.0, 0.15};
  c.too_wide = {{"Box10x12x8cm", box_spec({0.10, 0.12, 0.08}, 0.0), ""}, {"Cylinder10x15cm", wide_cylinder, ""}};
  // The box wins and is closed across its narrow side; its pre-grasp comes from above.
  c.closes.push_back(narrow_box(within_deg(5.0), [](const Grasp& best, const ObjectFrameSpec&, const ObjectFrame&,
                                                    const GripperModel&) {
    EXPECT_EQ(primitive(best), double(int(shape_primitives::Primitive::box)));
    EXPECT_LT(best.approach_axis_world().z(), -0.999);
  }));
  // A 5 cm upright cylinder (6 cm would need exactly the 8 cm opening with 1 cm clearance each side:
  // a fit a fraction of a millimetre wide rejects it): the cylinder wins, closed across its axis
  // (within asin 0.1) from the side.
  ObjectFrameSpec upright = cylinder_spec(0.05, 0.18, false);
  upright.elevation_rad = 0.5;
  c.closes.push_back({"AnUprightCylinderAcrossItsAxisFromTheSide", upright, Eigen::Vector3d::UnitZ(), Closing::across,
                      [](const GripperModel&) { return std::asin(0.1); },
                      [](const Grasp& best, const ObjectFrameSpec&, const ObjectFrame&, const GripperModel&) {
                        EXPECT_EQ(primitive(best), double(int(shape_primitives::Primitive::cylinder)));
                        EXPECT_NEAR(best.metrics.at("radius_m"), 0.025, 0.004);
                        EXPECT_LT(std::abs(best.approach_axis_world().z()), 0.1);  // a side grasp
                      }});
  // Every object is at most 7 cm across its narrow side: 12 of 16 views must give a grasp.
  c.properties.push_back({"RandomBoxesAndCylinders", 16, random_box_or_cylinder_spec,
                          [](const ObjectFrameSpec&, const GripperModel&) { return Expect::mostly_ok; }, 0.75});
  return c;
}

GRASPBENCH_GRASP_CONTRACT(ShapePrimitives, shape_primitives_contract);

}  // namespace
