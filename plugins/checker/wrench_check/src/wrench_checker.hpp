#pragma once
/// \file wrench_checker.hpp
/// Analytic grasp check (docs/physics_check.md, "Analytic judge: wrench_check"): close the
/// gripper kinematically on the object at its true pose, build the grasp wrench space of the
/// contacts, and judge the grasp by force closure and by the loads bullet_check applies.

#include "closing.hpp"
#include "gws.hpp"

#include <graspbench/grasp_checker.hpp>
#include <graspbench/params.hpp>

#include <string>
#include <vector>

namespace graspbench::wrench_check {

/// Every number the check uses; defaults are the declared defaults (param_specs()).
struct CheckConfig {
  double finger_friction = 1.0;  ///< finger Coulomb coefficient; multiplied with the object's, as Bullet does [-]
  int friction_cone_edges = 6;   ///< edges of each linearised friction cone [-]
  ContactModel contact_model = ContactModel::soft_finger;
  double patch_radius_m = 0.005;  ///< soft finger: contact patch radius [m]
  /// Torques are divided by this length in the GWS [m]; 0: the object's largest vertex distance
  /// from its centre of mass, GraspIt!'s choice.
  double characteristic_length_m = 0.0;
  ClosingConfig closing;
  double pregrasp_offset_m = 0.08;     ///< approach start, back along -z_G (bullet_check's) [m]
  double approach_clearance_m = 0.0;   ///< gripper closer than this to the world before closing collides [m]
  /// Tug directions in the grasp frame as x, y, z triplets (bullet_check's default: ACRONYM's five).
  std::vector<double> shake_directions_grasp{0, 0, 1, 0, 2, 1, 0, -2, 1, 2, 0, 1, -2, 0, 1};
  double shake_force_scale = 1.0;  ///< tug force as a multiple of the object's weight [-]
  /// L-infinity epsilon beyond two soft fingers: largest Minkowski sum hulled; 0 turns it off [-]
  long linf_max_points = 1000;
};

std::vector<ParamSpec> param_specs();
CheckConfig config_from_params(const ParamSet& params);

/// One check; never throws (failures come back as status error / invalid_input).
CheckResult run_check(const CheckConfig& config, const CheckRequest& request);

}  // namespace graspbench::wrench_check
