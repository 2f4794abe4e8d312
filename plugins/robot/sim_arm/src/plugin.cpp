// Plugin entry of sim_arm: declares the parameters and creates a SimArm.
#include "sim_arm.hpp"

#include <graspbench/config.hpp>
#include <graspbench/plugin.hpp>

#include <filesystem>

namespace graspbench::sim_arm {
namespace {

/// What an experiment can set: the arm's files as written, and SimArmConfig's numbers.
struct Params {
  std::string urdf = "robots/ur5/ur5.urdf";
  std::string sidecar;
  SimArmConfig arm;
};

// Every parameter once; the numeric defaults are SimArmConfig's initialisers.
void describe(ParamVisitor& v, Params& p) {
  v.text("urdf", p.urdf, {}, "URDF of the arm, collision geometry as boxes/cylinders/spheres (docs/planning.md)");
  v.text("sidecar", p.sidecar, {},
         "YAML with tip link, IK solver, home and disabled collision pairs; empty: <urdf>.yaml when present");
  v.real("planning_joint_limit_rad", p.arm.planning_joint_limit_rad, "rad", 0.1, 4 * M_PI,
         "revolute limits are clamped to +- this; pi by default (paper section III-D: pi plans better than 2 pi)");
  v.real("execution_check_step_rad", p.arm.execution_check_step_rad, "rad", 1e-4, 0.5,
         "largest joint step between two collision checks while executing a trajectory");
  v.text("collision_model", p.arm.collision_model, {"fcl", "spheres", "spheres_fcl"},
         "fcl: exact primitives; spheres: conservative sphere cover (never misses an FCL collision, "
         "rejects some free configurations); spheres_fcl (default): spheres, each contact confirmed "
         "by FCL (FCL's answers, cheaper)");
  v.integer("numeric_ik_restarts", p.arm.numeric_ik_restarts, 0, 1000,
            "random restarts of the damped-least-squares IK used for arms without a closed form");
}

/// The arm's files looked up beside the working folder, then in the data roots.
SimArmConfig with_files(const Params& p) {
  const std::filesystem::path cwd = std::filesystem::current_path();
  SimArmConfig config = p.arm;
  config.urdf_file = resolve_data_path(p.urdf, cwd);
  if (p.sidecar.empty()) {
    config.sidecar = std::filesystem::path(config.urdf_file).replace_extension(".yaml");
    return config;
  }
  config.sidecar = resolve_data_path(p.sidecar, cwd);
  if (!std::filesystem::exists(*config.sidecar)) throw Error("sim_arm: sidecar file not found: " + p.sidecar);
  return config;
}

Plugin* create(const ParamSet& params) { return new SimArm(with_files(read_config(describe, params))); }

PluginDescriptor make_descriptor() {
  return describe_plugin(PluginKind::robot_backend, "sim_arm",
                         "Simulated arm from a URDF (UR5 by default): FK, analytic/numeric IK, FCL collision, execution",
                         describe, &create);
}

}  // namespace
}  // namespace graspbench::sim_arm

GRASPBENCH_EXPORT_PLUGIN(graspbench::sim_arm::make_descriptor)
