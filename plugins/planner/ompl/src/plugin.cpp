// Plugin entry of the ompl motion planner.
#include "ompl_planner.hpp"
#include "planner_factory.hpp"

#include <graspbench/plugin.hpp>

namespace graspbench::ompl_planner {
namespace {

/// What an experiment can set: OmplPlannerConfig (planner_params as overrides) and the file of
/// per-planner parameters merged under them.
struct Params {
  OmplPlannerConfig planner;
  std::string planner_config;
};

// Every parameter once; the defaults are OmplPlannerConfig's initialisers.
void describe(ParamVisitor& v, Params& p) {
  v.text("planner", p.planner.planner, {},
         "OMPL planner class (e.g. RRTConnect, KPIECE1; MoveIt's KPIECE/BKPIECE/LBKPIECE accepted); "
         "BiTRRT is the paper's choice (section III-E)");
  v.map("planner_params", p.planner.planner_params,
        "OMPL planner parameters under OMPL's names (range, goal_bias, ...); override planner_config");
  v.text("planner_config", p.planner_config, {},
         "YAML file: planner name -> OMPL parameters (e.g. configs/planners/paper_table2.yaml); "
         "empty: OMPL defaults");
  v.real("collision_check_resolution_rad", p.planner.collision_check_resolution_rad, "rad", 1e-4, 1.0,
         "largest joint-space step between validity checks along a motion; converted to OMPL's "
         "fraction of the space extent (MoveIt's 0.005 fraction is 0.077 rad for 6 joints in +-pi)");
  v.text("objective", p.planner.objective, {"path_length", "planner_default"},
         "optimisation objective: path_length as MoveIt! sets it (the paper's setup; anytime planners "
         "then use their whole time), or the planner's own default");
  v.boolean("simplify", p.planner.simplify,
            "shortcut and smooth exact solutions (OMPL PathSimplifier), as MoveIt does");
  v.real("simplification_time_limit_s", p.planner.simplification_time_limit_s, "s", 0.0, 60.0,
         "cap on path simplification time");
  v.integer("projection_joints", p.planner.projection_joints, 1, 12,
            "projection for KPIECE/SBL/ProjEST/STRIDE: the first N joints (OMPL's default is random)");
}

/// MoveIt's aliases resolved to OMPL's class names; planner_config's entry merged under the
/// planner_params overrides.
OmplPlannerConfig resolved(Params p) {
  p.planner.planner = canonical_planner_name(p.planner.planner);
  p.planner.planner_params = merge_planner_params(p.planner.planner, p.planner_config, p.planner.planner_params);
  return p.planner;
}

Plugin* create(const ParamSet& params) { return new OmplPlanner(resolved(read_config(describe, params))); }

PluginDescriptor make_descriptor() {
  return describe_plugin(PluginKind::motion_planner, "ompl",
                         "Any geometric planner of OMPL 1.5 by name (BiTRRT by default, the paper's choice)", describe,
                         &create);
}

}  // namespace
}  // namespace graspbench::ompl_planner

GRASPBENCH_EXPORT_PLUGIN(graspbench::ompl_planner::make_descriptor)
