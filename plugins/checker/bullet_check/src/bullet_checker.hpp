#pragma once
/// \file bullet_checker.hpp
/// Physics grasp check in Bullet 3 (protocol in docs/physics_check.md):
/// settle -> approach from a pre-grasp offset -> close until the fingers stall -> lift -> shake
/// (tugs on the object) -> hold, then an outcome: success, slipped, dropped, approach_collision,
/// no_contact.

#include "convex_decomposition.hpp"
#include "rigid_gripper.hpp"

#include <graspbench/grasp_checker.hpp>
#include <graspbench/params.hpp>

#include <vector>

namespace graspbench::bullet_check {

/// How an under-actuated hand is simulated (docs/physics_check.md, "Speed work (session 4): the
/// under-actuated hand as rigid bodies").
enum class UnderactuatedModel {
  multibody,     ///< one Featherstone multibody: gantry joints, palm and phalanges as links
  rigid_bodies,  ///< a kinematic palm and hinged rigid phalanges (maximal coordinates)
};

/// Every number the check uses. Defaults are the plugin's declared defaults (see param_specs()).
struct CheckConfig {
  // Integration (fixed, so runs are bit-for-bit repeatable).
  double time_step_s = 1.0 / 240.0;  ///< fixed physics step [s]
  int solver_iterations = 30;        ///< sequential-impulse iterations per step [-]
  /// Settle and approach (free motion) only: a step's iterations stop once one changes the
  /// impulses by less than this, squared and summed over the rows [(N s)^2]; 0: all iterations.
  double free_motion_residual = 1e-9;
  /// Contact points of one gripper link's patch of one normal, over all the object's convex
  /// pieces it touches, given to the solver each step: the deepest, then the most spread
  /// (Bullet's four-point manifold reduction across pieces; 0: all) [-].
  int max_solver_points_per_patch = 4;
  double patch_normal_tolerance_rad = 0.035;  ///< normals within this angle form one patch [rad]
  double collision_margin_m = 0.001; ///< margin of every convex shape [m] (Bullet's 0.04 default floats objects)
  /// Object pieces with at most this many hull vertices (and every box, when > 0) collide by
  /// separating axes and face clipping (full contact patches) instead of GJK's point a step [-].
  int polyhedral_contact_max_vertices = 64;
  /// Box-hull pairs that a separating axis proves farther apart than GJK reaches are not given to
  /// GJK (separated_pairs.hpp); the contacts are the same bit for bit. Off: Bullet tests them all.
  bool skip_separated_pairs = true;
  /// Rigid-body rows solved by SSE2 code doing Bullet's scalar arithmetic in its order
  /// (row_solver.hpp): the same impulses bit for bit, faster. Off: Bullet's scalar rows.
  bool sse2_rows = true;

  // Gripper model.
  UnderactuatedModel underactuated_model = UnderactuatedModel::rigid_bodies;
  /// Solver iterations per step when the hand is rigid bodies (warm-started contact rows) [-].
  int rigid_solver_iterations = 25;
  /// Rigid-body hand: its joint rows start each step from this fraction of their last impulse,
  /// as Bullet's contact rows do (0.85); 0: Bullet's cold start of joint rows [-].
  double rigid_joint_warm_start = 0.85;
  double finger_friction = 1.0;        ///< finger/palm Coulomb coefficient; Bullet multiplies it with the object's [-]
  /// Radius of a finger pad's contact patch (soft finger) [m]. Each finger contact point gets
  /// a torsional friction limit of (2/3) mu r per unit normal force (uniform pressure on a disc),
  /// mu being the combined Coulomb coefficient. 0: no torsional friction beyond the patch's points.
  double finger_patch_radius_m = 0.005;
  double finger_link_mass_kg = 0.08;   ///< mass of each finger link (heavier links converge better) [kg]
  /// Reflected actuator inertia added about each finger hinge (under-actuated phalanges): the
  /// joint stops of a light two-link chain otherwise converge too slowly [kg m^2].
  double finger_armature_kgm2 = 2e-3;
  double gantry_link_mass_kg = 1.0;    ///< mass of each of the palm's three prismatic gantry links [kg]
  double gantry_max_force_n = 2000.0;  ///< force limit of the gantry motors that carry the palm [N]
  double gantry_gain = 0.3;            ///< fraction of the palm's position error corrected per step [-]
  double parallel_close_speed_mps = 0.1;  ///< closing speed of each parallel-jaw finger [m/s]
  double underactuated_close_speed_radps = 2.0;  ///< proximal joint closing speed [rad/s]
  /// The two fingers' actuated joints (pads, or proximal joints) are linked symmetrically, as
  /// by the single actuator of a 2F-85 or a one-motor hand.
  bool couple_fingers = true;
  double distal_speed_ratio = 1.0;     ///< free-space coupling: distal speed / proximal speed [-]
  double distal_torque_ratio = 1.0;    ///< distal torque limit / (tip force x distal length) [-]
  double proximal_max_angle_rad = 1.6; ///< proximal joint travel from open [rad]
  double distal_max_angle_rad = 1.6;   ///< distal joint travel relative to the proximal [rad]

  // Protocol.
  double settle_duration_s = 0.1;      ///< object settles on the table before the approach [s]
  double pregrasp_offset_m = 0.08;     ///< start of the approach, back along -z_G from the grasp [m]
  double approach_speed_mps = 0.2;     ///< approach speed along z_G [m/s]
  double approach_contact_tolerance_m = 0.0;  ///< gripper contact distance below which the approach collides [m]
  /// The approach is not simulated when the volume every gripper box sweeps on it (the hull of
  /// its corners at the pre-grasp and grasp poses) clears everything by this: the palm is put at
  /// the grasp at rest. It must exceed the gripper boxes' contact breaking threshold (about 2 mm
  /// for a palm, within which speculative points form) and one step of approach travel (0.8 mm);
  /// 0: always simulate [m].
  double approach_skip_clearance_m = 0.003;
  double max_close_duration_s = 1.0;   ///< closing gives up (and evaluates) after this [s]
  double stall_speed_fraction = 0.05;  ///< a finger joint stalls when its mean speed over the window is below this fraction of its commanded speed [-]
  double stall_duration_s = 0.05;      ///< window of the stall test; all finger joints stalled over it ends the closing [s]
  double lift_height_m = 0.15;         ///< lift along world +z [m]
  double lift_duration_s = 0.5;        ///< smooth (cubic) lift profile duration [s]
  /// Tug directions in the grasp frame G, as triplets (x, y, z); each is normalised. Default:
  /// ACRONYM's (0,0,1), (0,+-2,1), (+-2,0,1): +z_G pulls the object out of the hand's mouth.
  std::vector<double> shake_directions_grasp{0, 0, 1, 0, 2, 1, 0, -2, 1, 2, 0, 1, -2, 0, 1};
  double shake_tug_duration_s = 0.5;   ///< duration of each tug [s]
  double shake_force_scale = 1.0;      ///< tug force as a multiple of the object's weight [-]
  double hold_duration_s = 0.5;        ///< hold after the shake [s]
  double contact_distance_m = 0.002;   ///< finger-object points closer than this count as contact [m]
  double slip_threshold_m = 0.01;      ///< held with more object displacement than this is `slipped` [m]
  double drop_distance_m = 0.05;       ///< object this far from its grasped place (palm frame) is dropped [m]
  double drop_timeout_s = 0.1;         ///< no finger contact this long after closing is `dropped` [s]
  /// The object moved this far (from its settled pose) while closing, before any finger joint
  /// stalled, and no finger holds it at the end of closing: `pushed` rather than `no_contact` [m].
  double push_distance_m = 0.01;
  /// A tug or the hold ends early once the object has moved less than this in the palm frame
  /// over the last `settled_window_s` (quasi-static: the rest of the phase changes nothing) [m].
  double settled_motion_m = 1e-4;
  double settled_window_s = 0.05;      ///< window of the settled test [s]
  /// A tug or the hold lasts at least this before it may end early [s]: one settled window
  /// after the load's onset and two steps, since the contacts answer a step load within a step.
  double min_tug_duration_s = 0.06;

  // Robustness trials.
  double position_noise_m = 0.0;  ///< std-dev of a seeded perturbation of the grasp position, each axis [m]
  double angle_noise_rad = 0.0;   ///< std-dev of a seeded rotation of the grasp, each axis [rad]

  // Object pieces and debug output.
  DecompositionConfig decomposition;
  int trace_stride = 4;  ///< write every n-th step to the trace file [-]
};

/// The rigid-body hand's settings from the check's configuration; the collision filter
/// (group, mask) is left to the caller.
RigidGripperSpec rigid_gripper_spec(const CheckConfig& config);

/// The declared parameters (names, defaults, units, ranges) of the plugin.
std::vector<ParamSpec> param_specs();
/// A config from validated parameters (every declared name present). Throws Error on a bad
/// combination (e.g. shake_directions_grasp not a list of triplets).
CheckConfig config_from_params(const ParamSet& params);

/// One collision box of the simulated gripper.
struct ColliderBox {
  std::string name;                  ///< palm, finger_link_<i> (trace order)
  Eigen::Isometry3d T_base_box;      ///< box centre in the grasp frame at the grasp pose
  Eigen::Vector3d size_m;            ///< full edge lengths incl. the collision margin
};
/// The gripper's collision boxes exactly as run_check builds them, open at `opening_m`
/// (parallel jaw; 0: the maximum), in the grasp frame G. Throws Error for an unusable gripper.
std::vector<ColliderBox> gripper_collision_boxes(const CheckConfig& config, const GripperModel& gripper,
                                                 double opening_m);

/// Runs one check. Never throws: failures come back as status error / invalid_input.
CheckResult run_check(const CheckConfig& config, const CheckRequest& request, Rng& rng);

/// The scene's target decomposed into the in-process cache (GraspChecker::prepare): the host
/// calls it before forking the trials, which then inherit the decomposition.
void prepare_scene(const CheckConfig& config, const Scene& scene);

}  // namespace graspbench::bullet_check
