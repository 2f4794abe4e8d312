#pragma once
/// \file gws.hpp
/// Grasp wrench space of a set of contacts (docs/physics_check.md, "Analytic judge"):
/// linearised friction cones, soft-finger torsion, the L1 and L-infinity hulls GraspIt! builds
/// (Ferrari & Canny's epsilon and volume), and the largest load a grip force can resist.

#include <Eigen/Core>

#include <string>
#include <vector>

namespace graspbench::wrench_check {

using Wrenches = Eigen::Matrix<double, 6, Eigen::Dynamic>;  ///< columns (f [N], tau [N m]) or scaled
using Wrench = Eigen::Matrix<double, 6, 1>;

/// One contact on the object, all in one frame (the caller's; the grasp frame in the checker).
struct Contact {
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal_out = Eigen::Vector3d::UnitZ();  ///< object's outward surface normal (unit)
  int side = 0;  ///< which finger (actuator side) pushes here: its grip force bounds the normal forces
  int link = 0;  ///< pad, or proximal (0) / distal (1) phalanx
};

enum class ContactModel { frictionless, point, soft_finger };

struct WrenchModel {
  ContactModel model = ContactModel::soft_finger;
  int cone_edges = 6;           ///< edges of the linearised Coulomb cone [-]
  double friction = 0.8;        ///< Coulomb coefficient between finger and object [-]
  double patch_radius_m = 0.005;  ///< soft finger: radius of the circular contact patch [m]
  Eigen::Vector3d centre_of_mass_m = Eigen::Vector3d::Zero();  ///< torques are taken about it
};

/// Primitive wrenches of every contact for a unit normal force: cone edges (and, for soft
/// fingers, the two pure-torsion rays), physical units (N, N m). `contact_of` gets the contact
/// index of each column.
Wrenches primitive_wrenches(const std::vector<Contact>& contacts, const WrenchModel& model,
                            std::vector<int>* contact_of);

/// Torsional friction torque per newton of normal force of a uniform-pressure circular patch,
/// (2/3) mu a [m].
double torsion_coefficient_m(const WrenchModel& model);

/// Quality of a hull of wrenches that are already scaled (torque / characteristic length).
struct HullQuality {
  bool force_closure = false;  ///< the origin lies strictly inside the hull
  double epsilon = 0.0;  ///< distance from the origin to the nearest facet; <= 0 without closure
  double volume = 0.0;   ///< 6-D volume of the hull (0 when the wrenches span fewer than 6 dimensions)
  int facets = 0;
  int rank = 0;          ///< dimension spanned by the wrenches
  std::string error;     ///< qhull's failure, when it failed
};

/// Convex hull by Qhull (libqhull_r): first without pre-merging, then with GraspIt!'s options.
HullQuality hull_quality(const Wrenches& scaled);

/// GraspIt!'s L-infinity point set: every sum of one primitive wrench (or none) per contact,
/// prod (k_i + 1) points. Empty when that count exceeds `max_points`.
Wrenches minkowski_sum_with_zero(const Wrenches& scaled, const std::vector<int>& contact_of, int contacts,
                                 long max_points);

/// Ferrari & Canny's epsilon of GraspIt!'s L-infinity GWS of exactly two soft-finger contacts,
/// exact, without the Minkowski sum (docs/physics_check.md, "Quality"). The GWS is P_0 + P_1,
/// P_i = conv({0} u contact i's primitive wrenches); each facet of a Minkowski sum is F_0 + F_1
/// for faces F_i whose direction spaces are independent and add up to 5 dimensions, so its normal
/// is among the normals of those face pairs, whose faces are known from the cone's structure (a
/// pyramid with apex 0 over the bipyramid of the cone-edge polygon and the two torsion rays). epsilon = min over unit v of the support function h(v) = sum_i max(0,
/// max_j v . w_ij), and every v gives h(v) >= epsilon, so the minimum over the candidate
/// normals is epsilon. `scaled` and `contact_of` as primitive_wrenches() lays them out (scaled);
/// the wrenches must span 6 dimensions. NaN when not applicable (not two contacts, not soft
/// fingers, fewer than 3 cone edges, no friction or no patch).
double epsilon_linf_two_contacts(const Wrenches& scaled, const std::vector<int>& contact_of, const WrenchModel& model);

/// Largest alpha such that the contacts can balance alpha x `load` (the load's wrench on the
/// object, N and N m about the centre of mass) with normal forces whose sum per side is at most
/// `grip_force_n` (linear programme, GLPK). Returns 0 when only alpha = 0 is feasible.
class LoadCapacity {
 public:
  LoadCapacity(const Wrenches& primitive, const std::vector<int>& side_of, int sides, double grip_force_n);
  ~LoadCapacity();
  LoadCapacity(const LoadCapacity&) = delete;
  LoadCapacity& operator=(const LoadCapacity&) = delete;
  double max_scale(const Wrench& load);

 private:
  void* lp_ = nullptr;  // glp_prob
  int columns_ = 0;
};

}  // namespace graspbench::wrench_check
