#include "bullet_checker.hpp"
#include "rigid_gripper.hpp"
#include "swept_clearance.hpp"
#include "row_solver.hpp"
#include "separated_pairs.hpp"
#include "table_contact.hpp"

#include <graspbench/rng.hpp>
#include <graspbench/error.hpp>
#include <graspbench/gripper_geometry.hpp>
#include <graspbench/json_io.hpp>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyGearConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <Eigen/Eigenvalues>

#include <chrono>
#include <cmath>
#include <fstream>
#include <algorithm>
#include <iomanip>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>

namespace graspbench::bullet_check {

// ---------------------------------------------------------------------------------------------
// Parameters
// ---------------------------------------------------------------------------------------------

// Every parameter once (params.hpp): name, unit, range and doc here; the default is
// CheckConfig's in-class initialiser.
void describe(ParamVisitor& v, CheckConfig& c) {
  v.real("time_step_s", c.time_step_s, "s", 1e-4, 0.02,
         "Fixed physics step; 240 Hz holds grasps at 17-50 ms a check (shared/notes/bullet.md).");
  v.integer("solver_iterations", c.solver_iterations, 1, 1000,
            "Sequential-impulse iterations per step; more converge finger forces better, cost linearly.");
  v.real("free_motion_residual", c.free_motion_residual, "", 0.0, 1.0,
         "Settle and approach only: a step's iterations stop once one changes the impulses by less than "
         "this (squared, summed over rows; Bullet's least-squares residual); 0: always all iterations.");
  v.integer("max_solver_points_per_patch", c.max_solver_points_per_patch, 0, 1000,
            "Contact points of one gripper link's patch of one normal (over all object pieces it "
            "touches) given to the solver each step: the deepest, then the most spread (0: all).");
  v.real("patch_normal_tolerance_rad", c.patch_normal_tolerance_rad, "rad", 0.0, 0.5,
         "Contact normals within this angle of a patch's first point belong to that patch.");
  v.real("collision_margin_m", c.collision_margin_m, "m", 0.0, 0.01,
         "Margin of every convex shape; Bullet's 0.04 m hull default would float objects.");
  v.boolean("skip_separated_pairs", c.skip_separated_pairs,
            "Box-hull pairs a separating axis proves farther apart than GJK reaches skip GJK (the "
            "same contacts bit for bit, fewer collision tests); off: Bullet tests every pair.");
  v.boolean("sse2_rows", c.sse2_rows,
            "Rigid-body solver rows by SSE2 code doing Bullet's scalar arithmetic in its order (the same "
            "impulses bit for bit); off: Bullet's scalar rows.");
  v.choice("underactuated_model", c.underactuated_model,
           {{"multibody", UnderactuatedModel::multibody}, {"rigid_bodies", UnderactuatedModel::rigid_bodies}},
           "Under-actuated hands: one Featherstone multibody, or a kinematic palm with hinged rigid "
           "phalanges (cheaper, warm-started rows). Parallel jaws are always a multibody.");
  v.integer("rigid_solver_iterations", c.rigid_solver_iterations, 1, 1000,
            "Sequential-impulse iterations per step for an under-actuated hand as rigid bodies.");
  v.real("rigid_joint_warm_start", c.rigid_joint_warm_start, "", 0.0, 1.0,
         "Rigid-body hand: joint rows start each step from this fraction of their last impulse "
         "(Bullet warm-starts contact rows by 0.85, joint rows not at all: 0).");
  v.real("finger_friction", c.finger_friction, "", 0.0, 5.0,
         "Finger and palm friction; Bullet multiplies it with the object's, so 1 gives the object's.");
  v.real("finger_patch_radius_m", c.finger_patch_radius_m, "m", 0.0, 0.05,
         "Soft-finger contact patch radius: torsional friction (2/3) mu r per unit normal force "
         "at every finger contact point (0: none).");
  v.real("finger_link_mass_kg", c.finger_link_mass_kg, "kg", 0.001, 10.0,
         "Mass of each finger link or phalanx; light links make the solver under-deliver force.");
  v.real("finger_armature_kgm2", c.finger_armature_kgm2, "kg m^2", 0.0, 1.0,
         "Reflected actuator inertia added about each finger hinge; keeps joint stops converged.");
  v.real("gantry_link_mass_kg", c.gantry_link_mass_kg, "kg", 0.01, 100.0,
         "Mass of each prismatic gantry link carrying the palm.");
  v.real("gantry_max_force_n", c.gantry_max_force_n, "N", 1.0, 1e6,
         "Force limit of the gantry motors (the arm's stiffness stand-in).");
  v.real("gantry_gain", c.gantry_gain, "", 0.0, 1.0,
         "Fraction of the palm's position error the gantry corrects per step.");
  v.real("parallel_close_speed_mps", c.parallel_close_speed_mps, "m/s", 1e-3, 2.0,
         "Closing speed of each parallel-jaw finger.");
  v.real("underactuated_close_speed_radps", c.underactuated_close_speed_radps, "rad/s", 1e-2, 20.0,
         "Closing speed of each proximal joint of an under-actuated finger.");
  v.boolean("couple_fingers", c.couple_fingers,
            "Link the two fingers' actuated joints symmetrically (one actuator for both), as in "
            "single-motor grippers; off: each finger force-limited on its own.");
  v.real("distal_speed_ratio", c.distal_speed_ratio, "", 0.0, 10.0,
         "Under-actuated coupling in free space: distal joint speed over proximal joint speed.");
  v.real("distal_torque_ratio", c.distal_torque_ratio, "", 0.0, 10.0,
         "Distal torque limit over (tip force limit x distal length).");
  v.real("proximal_max_angle_rad", c.proximal_max_angle_rad, "rad", 0.1, 3.0,
         "Travel of the proximal joint from open.");
  v.real("distal_max_angle_rad", c.distal_max_angle_rad, "rad", 0.0, 3.0,
         "Travel of the distal joint relative to the proximal phalanx.");
  v.real("settle_duration_s", c.settle_duration_s, "s", 0.0, 5.0,
         "Object settles on the table, gripper at the pre-grasp pose, before the approach.");
  v.real("pregrasp_offset_m", c.pregrasp_offset_m, "m", 0.0, 1.0,
         "Approach start, back from the grasp along -z_G.");
  v.real("approach_speed_mps", c.approach_speed_mps, "m/s", 1e-3, 5.0, "Approach speed along z_G.");
  v.real("approach_contact_tolerance_m", c.approach_contact_tolerance_m, "m", -0.01, 0.01,
         "A gripper contact closer than this before closing is approach_collision (0: touching).");
  v.real("approach_skip_clearance_m", c.approach_skip_clearance_m, "m", 0.0, 0.05,
         "The approach is not simulated (palm put at the grasp at rest) when every gripper box's swept "
         "volume clears the table, obstacles and object by this; must exceed the contact breaking "
         "threshold and one step of approach travel (0: always simulate).");
  v.real("max_close_duration_s", c.max_close_duration_s, "s", 0.01, 10.0,
         "Closing ends (and is evaluated) after this even without a stall.");
  v.real("stall_speed_fraction", c.stall_speed_fraction, "", 0.0, 1.0,
         "A finger joint is stalled when its mean speed over stall_duration_s is below this fraction "
         "of its commanded speed.");
  v.real("stall_duration_s", c.stall_duration_s, "s", 0.0, 1.0,
         "Window of the stall test: all finger joints stalled over it ends the closing.");
  v.real("lift_height_m", c.lift_height_m, "m", 0.0, 2.0, "Lift along world +z (issue 5: 0.15 m).");
  v.real("lift_duration_s", c.lift_duration_s, "s", 0.01, 10.0, "Duration of the smooth (cubic) lift.");
  v.list("shake_directions_grasp", c.shake_directions_grasp, "",
         "Tug directions in the grasp frame as x,y,z triplets (normalised); ACRONYM's five by default.");
  v.real("shake_tug_duration_s", c.shake_tug_duration_s, "s", 0.0, 10.0, "Duration of each tug.");
  v.real("shake_force_scale", c.shake_force_scale, "", 0.0, 100.0,
         "Tug force as a multiple of the object's weight (ACRONYM: 1).");
  v.real("hold_duration_s", c.hold_duration_s, "s", 0.0, 10.0, "Hold after the shake.");
  v.real("contact_distance_m", c.contact_distance_m, "m", 0.0, 0.02,
         "Finger-object points closer than this count as contacts.");
  v.real("slip_threshold_m", c.slip_threshold_m, "m", 0.0, 1.0,
         "Held with a larger object displacement in the palm frame is `slipped`.");
  v.real("drop_distance_m", c.drop_distance_m, "m", 0.0, 2.0,
         "Object displaced this far in the palm frame is `dropped`.");
  v.real("drop_timeout_s", c.drop_timeout_s, "s", 0.0, 5.0,
         "No finger-object contact this long after closing is `dropped`.");
  v.real("push_distance_m", c.push_distance_m, "m", 0.0, 1.0,
         "Object moved this far while closing before any finger stalled, and not held at the end: pushed.");
  v.real("settled_motion_m", c.settled_motion_m, "m", 0.0, 0.01,
         "A tug or the hold ends early once the object moved less than this over settled_window_s (0: never).");
  v.real("settled_window_s", c.settled_window_s, "s", 0.0, 1.0, "Window of the settled test.");
  v.real("min_tug_duration_s", c.min_tug_duration_s, "s", 0.0, 10.0,
         "A tug or the hold lasts at least this before it may end early.");
  v.real("position_noise_m", c.position_noise_m, "m", 0.0, 0.1,
         "Std-dev of a seeded perturbation of the grasp position per axis (0: none).");
  v.real("angle_noise_rad", c.angle_noise_rad, "rad", 0.0, 1.0,
         "Std-dev of a seeded rotation of the grasp about each grasp axis (0: none).");
  v.integer("polyhedral_contact_max_vertices", c.polyhedral_contact_max_vertices, 0, 100000,
            "Object pieces with at most this many hull vertices (and all boxes, when > 0) use "
            "face-clipping contacts instead of one GJK point a step.");
  v.integer("decomposition_cells", c.decomposition.cells_per_longest_axis, 1, 16,
            "Grid cells along the longest axis when a concave mesh is split into convex pieces.");
  v.integer("max_hull_vertices", c.decomposition.max_hull_vertices, 0, 100000,
            "Hull vertices kept per convex piece (farthest-point subset, 0: all); cost grows with it.");
  v.real("merge_tolerance", c.decomposition.merge_tolerance, "", 0.0, 1.0,
         "Touching cell pieces merge while their joint hull adds at most this volume fraction.");
  v.real("convex_volume_ratio", c.decomposition.convex_volume_ratio, "", 0.0, 1.0,
         "Mesh volume / hull volume at or above which the object is one convex hull.");
  v.integer("trace_stride", c.trace_stride, 1, 1000, "Write every n-th physics step to the trace file.");
}

std::vector<ParamSpec> param_specs() { return graspbench::param_specs(describe); }

CheckConfig config_from_params(const ParamSet& p) {
  CheckConfig c = read_config(describe, p);
  if (c.shake_directions_grasp.size() % 3 != 0) {
    throw Error("bullet_check: shake_directions_grasp must hold x,y,z triplets, got " +
                std::to_string(c.shake_directions_grasp.size()) + " numbers");
  }
  for (std::size_t i = 0; i < c.shake_directions_grasp.size(); i += 3) {
    const Eigen::Vector3d d(c.shake_directions_grasp[i], c.shake_directions_grasp[i + 1],
                            c.shake_directions_grasp[i + 2]);
    if (!(d.norm() > 0)) throw Error("bullet_check: shake direction " + std::to_string(i / 3) + " is zero");
  }
  return c;
}

// ---------------------------------------------------------------------------------------------
// The world
// ---------------------------------------------------------------------------------------------
namespace {

// Collision filter groups: the object meets everything, the gripper meets the object and the
// static world, the gantry's carrier links meet nothing (they have colliders only because Bullet
// ignores a joint motor on a link without one).
constexpr int kGroupStatic = 1;
constexpr int kGroupObject = 2;
constexpr int kGroupGripper = 4;
constexpr int kGroupCarrier = 8;

// Links of the gripper multibody.
constexpr int kLiftLink = 0;         // prismatic carrier along world +z
constexpr int kPalmLink = 1;         // prismatic along z_G, carries the palm box
constexpr int kFirstFingerLink = 2;  // pads, or proximal/distal phalanges of each finger

// User index of each collision object: what it is, for contact classification.
enum Role : int { kRoleNone = 0, kRoleStatic = 1, kRoleObject = 2, kRolePalm = 3, kRoleFinger = 4, kRoleCarrier = 5 };

btVector3 to_bt(const Eigen::Vector3d& v) { return btVector3(btScalar(v.x()), btScalar(v.y()), btScalar(v.z())); }
Eigen::Vector3d to_eigen(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }
btTransform to_bt(const Eigen::Isometry3d& T) {
  const Eigen::Quaterniond q(T.linear());
  return btTransform(btQuaternion(btScalar(q.x()), btScalar(q.y()), btScalar(q.z()), btScalar(q.w())),
                     to_bt(T.translation()));
}
Eigen::Isometry3d to_eigen(const btTransform& t) {
  const btQuaternion q = t.getRotation();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  T.translation() = to_eigen(t.getOrigin());
  return T;
}

/// One finger joint driven by a motor: its link, direction and limits.
struct FingerJoint {
  int link = -1;
  btMultiBodyJointMotor* motor = nullptr;
  double close_speed = 0.0;   ///< commanded closing speed [m/s or rad/s], positive closes
  double max_impulse = 0.0;   ///< motor impulse limit per step (force or torque x dt)
  double open_position = 0.0; ///< joint position before closing
};

/// The object's Bullet shapes: a compound of convex hulls in the principal frame at the true
/// centre of mass (a compound's body origin is its centre of mass in Bullet). Collision shapes
/// are read-only during simulation, so one set serves every check of the same object; building
/// them (polyhedral features especially) would otherwise cost milliseconds a check.
struct ObjectShapes {
  std::shared_ptr<const ConvexDecomposition> decomposition;  // keeps the cache key alive
  double margin_m = 0.0;
  int polyhedral_max_vertices = 0;
  std::vector<std::unique_ptr<btConvexHullShape>> hulls;
  std::unique_ptr<btCompoundShape> compound;
  Eigen::Isometry3d T_object_body = Eigen::Isometry3d::Identity();
  Eigen::Vector3d inertia_per_density_body = Eigen::Vector3d::Zero();  ///< principal moments [m^5]
};

std::shared_ptr<const ObjectShapes> build_object_shapes(const std::shared_ptr<const ConvexDecomposition>& d,
                                                        const CheckConfig& config) {
  auto shapes = std::make_shared<ObjectShapes>();
  shapes->decomposition = d;
  shapes->margin_m = config.collision_margin_m;
  shapes->polyhedral_max_vertices = config.polyhedral_contact_max_vertices;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(d->inertia_per_density_com);
  Eigen::Matrix3d R = eig.eigenvectors();
  if (R.determinant() < 0) R.col(2) = -R.col(2);
  shapes->T_object_body.linear() = R;
  shapes->T_object_body.translation() = d->com_object;
  shapes->inertia_per_density_body = eig.eigenvalues();
  const Eigen::Isometry3d T_body_object = shapes->T_object_body.inverse();
  shapes->compound = std::make_unique<btCompoundShape>(true, static_cast<int>(d->pieces_object.size()));
  for (const auto& piece : d->pieces_object) {
    auto hull = std::make_unique<btConvexHullShape>();
    for (const auto& p : piece) hull->addPoint(to_bt(T_body_object * p), false);
    // Margin first: recalcLocalAabb() bakes the current margin into the cached local box, and
    // getAabb() adds the margin again. With Bullet's 0.04 m default baked in, every piece's box
    // was 4 cm too large on each side, so each finger was tested (GJK) against most of a mug's
    // 57 pieces every step (154 piece pairs a step for 8 contact points, measured).
    hull->setMargin(btScalar(config.collision_margin_m));
    hull->recalcLocalAabb();
    // Face contact by separating axes and clipping gives full contact patches (torsional
    // friction) where GJK adds one point a step; it costs more on many-faced hulls.
    if (static_cast<int>(piece.size()) <= config.polyhedral_contact_max_vertices) hull->initializePolyhedralFeatures();
    shapes->compound->addChildShape(btTransform::getIdentity(), hull.get());
    shapes->hulls.push_back(std::move(hull));
  }
  shapes->compound->setMargin(btScalar(config.collision_margin_m));
  return shapes;
}

std::shared_ptr<const ObjectShapes> cached_object_shapes(const std::shared_ptr<const ConvexDecomposition>& d,
                                                         const CheckConfig& config) {
  static std::mutex mutex;
  static std::vector<std::shared_ptr<const ObjectShapes>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  for (const auto& s : cache) {
    if (s->decomposition == d && s->margin_m == config.collision_margin_m &&
        s->polyhedral_max_vertices == config.polyhedral_contact_max_vertices) {
      return s;
    }
  }
  if (cache.size() >= 64) cache.erase(cache.begin());  // bound memory over long experiments
  cache.push_back(build_object_shapes(d, config));
  return cache.back();
}

/// The dynamics world, with one change before each solve: the contact points between one
/// gripper link and the object, over all the object's convex pieces that link touches, form
/// patches of one normal (within `patch_normal_tolerance_rad`), and of each patch at most
/// `max_points_per_patch` reach the solver: the deepest, then each next the one farthest from
/// those kept. That is Bullet's own four-point reduction of one manifold, applied across the
/// pieces: a flat palm on a mug's wall meets four wall pieces with up to four points each, all
/// with the palm face's normal. For points of one normal between two rigid bodies, every
/// contact wrench the inner points could carry is a combination of the extremes', and the
/// Coulomb and torsion limits scale with the total normal force, so the rows of the inner
/// points only cost solver time. The other points are hidden from the solver for this step only
/// (distance above Bullet's processing threshold, which also clears their warm start) and
/// restored afterwards, so the manifolds, the contact counts and the narrowphase see them all.
class GraspWorld : public btMultiBodyDynamicsWorld {
 public:
  using btMultiBodyDynamicsWorld::btMultiBodyDynamicsWorld;

  void set_patch_limit(int max_points, double normal_tolerance_rad) {
    max_points_ = max_points;
    cos_same_normal_ = btCos(btScalar(normal_tolerance_rad));
  }
  /// Points hidden from the solver, summed over the steps so far.
  long hidden_points() const { return hidden_total_; }

  void solveConstraints(btContactSolverInfo& info) override {
    hide_inner_points();
    btMultiBodyDynamicsWorld::solveConstraints(info);
    for (const auto& h : hidden_) h.point->m_distance1 = h.distance;
    hidden_.clear();
  }

 private:
  struct Candidate {
    btManifoldPoint* point;
    int link;
  };
  struct Hidden {
    btManifoldPoint* point;
    btScalar distance;
  };

  void hide_inner_points() {
    if (max_points_ <= 0) return;
    collect_link_points();
    for (std::size_t begin = 0; begin < candidates_.size();) {
      std::size_t end = begin;
      while (end < candidates_.size() && candidates_[end].link == candidates_[begin].link) ++end;
      if (static_cast<int>(end - begin) > max_points_) limit_patches(begin, end);
      begin = end;
    }
  }

  /// The solver's points of every gripper-link/object manifold, grouped by link in the
  /// dispatcher's (deterministic) order.
  void collect_link_points() {
    candidates_.clear();
    btDispatcher* d = getDispatcher();
    for (int m = 0, n = d->getNumManifolds(); m < n; ++m) {
      btPersistentManifold* pm = d->getManifoldByIndexInternal(m);
      const int link = gripper_link(pm->getBody0(), pm->getBody1());
      if (link < 0) continue;
      for (int c = 0; c < pm->getNumContacts(); ++c) {
        btManifoldPoint& cp = pm->getContactPoint(c);
        if (cp.getDistance() <= pm->getContactProcessingThreshold()) candidates_.push_back({&cp, link});
      }
    }
    std::stable_sort(candidates_.begin(), candidates_.end(),
                     [](const Candidate& a, const Candidate& b) { return a.link < b.link; });
  }

  /// The gripper link of a gripper-link/object pair, or -1.
  static int gripper_link(const btCollisionObject* a, const btCollisionObject* b) {
    if (a->getUserIndex() == kRoleObject) std::swap(a, b);
    if (b->getUserIndex() != kRoleObject) return -1;
    const auto* link = btMultiBodyLinkCollider::upcast(a);
    if (link) return link->m_link;
    return a->getUserIndex() == kRolePalm || a->getUserIndex() == kRoleFinger ? RigidGripper::link_of(*a) : -1;
  }

  /// Splits one link's points [begin, end) into patches of one normal, each seeded by its first
  /// point, and thins every patch with more than max_points_.
  void limit_patches(std::size_t begin, std::size_t end) {
    patch_.assign(end - begin, -1);
    int patches = 0;
    for (std::size_t i = begin; i < end; ++i) {
      if (patch_[i - begin] >= 0) continue;
      const btVector3& n0 = candidates_[i].point->m_normalWorldOnB;
      for (std::size_t j = i; j < end; ++j) {
        if (patch_[j - begin] < 0 && candidates_[j].point->m_normalWorldOnB.dot(n0) >= cos_same_normal_) {
          patch_[j - begin] = patches;
        }
      }
      ++patches;
    }
    for (int p = 0; p < patches; ++p) {
      members_.clear();
      for (std::size_t i = begin; i < end; ++i) {
        if (patch_[i - begin] == p) members_.push_back(candidates_[i].point);
      }
      if (static_cast<int>(members_.size()) > max_points_) keep_extremes();
    }
  }

  /// Of the patch in members_, keeps the deepest point, then greedily the point farthest from
  /// those kept; hides the rest.
  void keep_extremes() {
    const std::size_t n = members_.size();
    std::size_t next = 0;
    for (std::size_t k = 1; k < n; ++k) {
      if (members_[k]->getDistance() < members_[next]->getDistance()) next = k;
    }
    gap_.assign(n, BT_LARGE_FLOAT);  // squared distance to the nearest kept point [m^2]
    kept_.assign(n, 0);
    for (int k = 0; k < max_points_; ++k) {
      kept_[next] = 1;
      const btVector3& p = members_[next]->getPositionWorldOnB();
      std::size_t best = n;
      for (std::size_t i = 0; i < n; ++i) {
        if (kept_[i]) continue;
        gap_[i] = std::min(gap_[i], (members_[i]->getPositionWorldOnB() - p).length2());
        if (best == n || gap_[i] > gap_[best]) best = i;
      }
      if (best == n) break;
      next = best;
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (kept_[i]) continue;
      hidden_.push_back({members_[i], members_[i]->m_distance1});
      members_[i]->m_distance1 = std::numeric_limits<btScalar>::max();  // above any processing threshold
      ++hidden_total_;
    }
  }

  int max_points_ = 0;
  btScalar cos_same_normal_ = 1;
  long hidden_total_ = 0;
  std::vector<Candidate> candidates_;
  std::vector<Hidden> hidden_;
  std::vector<int> patch_;
  std::vector<btManifoldPoint*> members_;
  std::vector<btScalar> gap_;
  std::vector<char> kept_;
};

// A hull takes the table's half-space path only while all its vertices are this far inside the
// top face's edges and less than this below its plane: more than any penetration of a resting or
// pushed piece (the solver holds them near the 1 mm margin), so the top face is then the box's
// nearest feature and its normal the contact normal (table_contact.hpp).
constexpr double kTableEdgeGuard_m = 0.01;

/// Everything Bullet needs for one check. Built fresh per check, so no state carries over and
/// a run depends on its inputs only (determinism).
class Sim {
 public:
  explicit Sim(const CheckConfig& config) : config_(config) {
    collision_config_ = std::make_unique<btDefaultCollisionConfiguration>();
    dispatcher_ = std::make_unique<btCollisionDispatcher>(collision_config_.get());
    btCollisionAlgorithmCreateFunc* box_hull =
        collision_config_->getCollisionAlgorithmCreateFunc(BOX_SHAPE_PROXYTYPE, CONVEX_HULL_SHAPE_PROXYTYPE);
    btCollisionAlgorithmCreateFunc* hull_box =
        collision_config_->getCollisionAlgorithmCreateFunc(CONVEX_HULL_SHAPE_PROXYTYPE, BOX_SHAPE_PROXYTYPE);
    if (config.skip_separated_pairs) {
      separated_pairs_ = std::make_unique<SeparatedPairs>(*dispatcher_, *collision_config_);
      box_hull = separated_pairs_->box_hull();
      hull_box = separated_pairs_->hull_box();
    }
    table_contact_ = std::make_unique<TableContact>(*dispatcher_, box_hull, hull_box, kTableEdgeGuard_m);
    broadphase_ = std::make_unique<btDbvtBroadphase>();
    if (config.sse2_rows) {
      solver_ = std::make_unique<Sse2ConstraintSolver>();
    } else {
      solver_ = std::make_unique<btMultiBodyConstraintSolver>();
    }
    world_ = std::make_unique<GraspWorld>(dispatcher_.get(), broadphase_.get(), solver_.get(), collision_config_.get());
    world_->set_patch_limit(config.max_solver_points_per_patch, config.patch_normal_tolerance_rad);
    world_->setGravity(btVector3(0, 0, btScalar(-kGravity)));
    world_->getSolverInfo().m_numIterations = config.solver_iterations;
  }

  ~Sim() {
    // Bullet's world does not own its objects but touches them on destruction: remove first.
    rigid_.reset();
    for (auto& c : constraints_) world_->removeMultiBodyConstraint(c.get());
    if (gripper_) world_->removeMultiBody(gripper_.get());
    for (auto& c : colliders_) world_->removeCollisionObject(c.get());
    for (auto& b : bodies_) world_->removeRigidBody(b.get());
  }

  static constexpr double kGravity = 9.81;

  btCollisionShape* keep(std::unique_ptr<btCollisionShape> shape) {
    shapes_.push_back(std::move(shape));
    return shapes_.back().get();
  }

  btRigidBody* add_static(btCollisionShape* shape, const Eigen::Isometry3d& T_world_shape, double friction) {
    btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape, btVector3(0, 0, 0));
    info.m_startWorldTransform = to_bt(T_world_shape);
    info.m_friction = btScalar(friction);
    bodies_.push_back(std::make_unique<btRigidBody>(info));
    btRigidBody* body = bodies_.back().get();
    body->setUserIndex(kRoleStatic);
    world_->addRigidBody(body, kGroupStatic, kGroupObject | kGroupGripper);
    return body;
  }

  btRigidBody* add_static_box(const Eigen::Vector3d& size_m, const Eigen::Isometry3d& T_world_centre, double friction) {
    auto box = std::make_unique<btBoxShape>(to_bt(0.5 * size_m));
    box->setMargin(btScalar(config_.collision_margin_m));
    if (config_.polyhedral_contact_max_vertices > 0) box->initializePolyhedralFeatures();
    btCollisionShape* shape = keep(std::move(box));
    return add_static(shape, T_world_centre, friction);
  }

  /// The table: a box under its top face whose hull contacts over the top's interior are found
  /// as against a half-space (table_contact.hpp; the same contacts without GJK).
  void add_table(const Table& table) {
    Eigen::Isometry3d T_world_centre = table.T_world_top;
    T_world_centre.translation() -= table.T_world_top.linear().col(2) * (0.5 * table.thickness_m);
    table_contact_->set_table(
        add_static_box(Eigen::Vector3d(table.size_m.x(), table.size_m.y(), table.thickness_m), T_world_centre,
                       table.friction));
  }
  const TableContactCounts& table_contact_counts() const { return table_contact_->counts(); }
  SeparatedPairCounts separated_pair_counts() const {
    return separated_pairs_ ? separated_pairs_->counts() : SeparatedPairCounts{};
  }

  void add_static_mesh(const Mesh& mesh, const Eigen::Isometry3d& T_world_mesh, double friction) {
    auto tri = std::make_unique<btTriangleMesh>();
    for (const auto& t : mesh.triangles) {
      tri->addTriangle(to_bt(mesh.vertices_m[t[0]]), to_bt(mesh.vertices_m[t[1]]), to_bt(mesh.vertices_m[t[2]]));
    }
    auto shape = std::make_unique<btBvhTriangleMeshShape>(tri.get(), true);
    shape->setMargin(btScalar(config_.collision_margin_m));
    meshes_.push_back(std::move(tri));
    add_static(keep(std::move(shape)), T_world_mesh, friction);
  }

  /// The object as a compound of its convex pieces, children expressed in the principal frame
  /// at the true centre of mass (a compound's body origin is its centre of mass in Bullet).
  btRigidBody* add_object(const ObjectModel& model, const std::shared_ptr<const ConvexDecomposition>& d,
                          const Eigen::Isometry3d& T_world_object) {
    object_shapes_ = cached_object_shapes(d, config_);
    T_object_body_ = object_shapes_->T_object_body;
    const double density = model.mass_kg / d->volume_m3;
    const Eigen::Vector3d inertia = (density * object_shapes_->inertia_per_density_body).cwiseMax(1e-12);
    btRigidBody::btRigidBodyConstructionInfo info(btScalar(model.mass_kg), nullptr, object_shapes_->compound.get(),
                                                  to_bt(inertia));
    info.m_startWorldTransform = to_bt(T_world_object * T_object_body_);
    info.m_friction = btScalar(model.friction);
    bodies_.push_back(std::make_unique<btRigidBody>(info));
    object_ = bodies_.back().get();
    object_->setUserIndex(kRoleObject);
    object_->setActivationState(DISABLE_DEACTIVATION);
    world_->addRigidBody(object_, kGroupObject, kGroupStatic | kGroupGripper);
    return object_;
  }

  Eigen::Isometry3d T_world_object() const { return to_eigen(object_->getWorldTransform()) * T_object_body_.inverse(); }

  /// The gripper as one multibody with a fixed base at the pre-grasp pose: a prismatic carrier
  /// along world +z (the lift) and a prismatic palm joint along z_G (the approach) move the palm
  /// through the solver with a force limit (not teleported), and the fingers hang off the palm.
  /// Two gantry joints, not three: every link costs solver time on every contact row.
  void add_gripper(const GripperModel& g, const Grasp& grasp, const Eigen::Isometry3d& T_world_base) {
    T_world_base_ = T_world_base;
    const bool parallel = g.type == GripperType::parallel_jaw;
    if (!parallel && config_.underactuated_model == UnderactuatedModel::rigid_bodies) {
      add_rigid_gripper(g, T_world_base);
      return;
    }
    // Link sizes and open positions: graspbench/gripper_geometry.hpp (shared with wrench_check).
    const int fingers = parallel ? 2 : 2 * 2;  // parallel: 2 pads; under-actuated: 2 x (proximal, distal)
    const int links = kFirstFingerLink + fingers;
    gripper_ = std::make_unique<btMultiBody>(links, 0.0, btVector3(0, 0, 0), true, false);
    gripper_->setBaseWorldTransform(to_bt(T_world_base));
    gripper_->setHasSelfCollision(false);
    gripper_->setLinearDamping(0.0);
    gripper_->setAngularDamping(0.0);
    const btQuaternion same = btQuaternion::getIdentity();
    const btVector3 zero(0, 0, 0);

    // Lift carrier (link 0) along world +z expressed in the base (= grasp) axes, then the palm
    // (link 1) along z_G.
    lift_axis_base_ = T_world_base.linear().transpose() * Eigen::Vector3d::UnitZ();
    const double m_carrier = config_.gantry_link_mass_kg;
    const btVector3 I_carrier(btScalar(1e-3 * m_carrier), btScalar(1e-3 * m_carrier), btScalar(1e-3 * m_carrier));
    gripper_->setupPrismatic(kLiftLink, btScalar(m_carrier), I_carrier, -1, same, to_bt(lift_axis_base_), zero, zero,
                             true);
    const Eigen::Vector3d palm_com_G(0, 0, -g.palm_offset_m - 0.5 * g.palm_size_m.z());
    auto palm_shape = std::make_unique<btBoxShape>(to_bt(0.5 * g.palm_size_m));
    const double m_palm = std::max(g.mass_kg - fingers * config_.finger_link_mass_kg, 0.05) + m_carrier;
    btVector3 I_palm;
    palm_shape->calculateLocalInertia(btScalar(m_palm), I_palm);
    gripper_->setupPrismatic(kPalmLink, btScalar(m_palm), I_palm, kLiftLink, same, btVector3(0, 0, 1), zero,
                             to_bt(palm_com_G), true);
    auto* carrier_shape = static_cast<btPolyhedralConvexShape*>(
        keep(std::make_unique<btBoxShape>(btVector3(btScalar(0.001), btScalar(0.001), btScalar(0.001)))));
    add_collider(kLiftLink, carrier_shape, kRoleCarrier, kGroupCarrier, 0, 0.0);
    palm_shape->setMargin(btScalar(config_.collision_margin_m));
    add_collider(kPalmLink, static_cast<btPolyhedralConvexShape*>(keep(std::move(palm_shape))), kRolePalm, kGroupGripper, kGroupStatic | kGroupObject,
                 config_.finger_friction);

    const double dt = config_.time_step_s;
    const double m_f = config_.finger_link_mass_kg;
    const double t = g.finger_thickness_m;
    if (parallel) {
      // Pads: joint position = the pad's inner face |y| in the grasp frame (half the opening).
      const double pad_z = -g.palm_offset_m + 0.5 * g.finger_depth_m;
      const double half_max = 0.5 * g.max_opening_m;
      for (int side = 0; side < 2; ++side) {
        const int link = kFirstFingerLink + side;
        const double s = side == 0 ? 1.0 : -1.0;  // +y pad, -y pad
        const Eigen::Vector3d pad_size(finger_width_m(g, side), t, g.finger_depth_m);
        auto pad = std::make_unique<btBoxShape>(to_bt(0.5 * pad_size));
        btVector3 I;
        pad->calculateLocalInertia(btScalar(m_f), I);
        const Eigen::Vector3d pivot_G(0, 0, pad_z);
        gripper_->setupPrismatic(link, btScalar(m_f), I, kPalmLink, same, btVector3(0, btScalar(s), 0),
                                 to_bt(pivot_G - palm_com_G), btVector3(0, btScalar(s * 0.5 * t), 0), true);
        pad->setMargin(btScalar(config_.collision_margin_m));
        add_collider(link, static_cast<btPolyhedralConvexShape*>(keep(std::move(pad))), kRoleFinger, kGroupGripper, kGroupStatic | kGroupObject,
                     config_.finger_friction);
        FingerJoint j;
        j.link = link;
        j.close_speed = -config_.parallel_close_speed_mps;  // the face moves towards y = 0
        j.max_impulse = g.max_grip_force_n * dt;
        j.open_position = open_pad_face_m(g, grasp.opening_width_m);
        fingers_.push_back(j);
        limits_.push_back({link, 0.0005, half_max});
      }
    } else {
      // Under-actuated: proximal hinge at the palm face, |y| = r1 + t/2, distal hinge at its tip;
      // both phalanges straight along +z_G when open, closing about +-x_G towards y = 0.
      const double Lp = g.proximal_length_m, Ld = g.distal_length_m;
      // Tip force F means torque F (Lp + Ld) at the proximal joint of a straight finger and F Ld
      // at the distal one; distal_torque_ratio scales the latter (the tendon's pulley ratio).
      const double tau_p = g.max_grip_force_n * (Lp + Ld);
      const double tau_d = config_.distal_torque_ratio * g.max_grip_force_n * Ld;
      for (int side = 0; side < 2; ++side) {
        const double s = side == 0 ? 1.0 : -1.0;
        const int prox = kFirstFingerLink + 2 * side, dist = prox + 1;
        const btVector3 axis(btScalar(s), 0, 0);  // +x on the +y finger closes it towards -y
        const double w = finger_width_m(g, side);
        auto p_shape = std::make_unique<btBoxShape>(btVector3(btScalar(0.5 * w), btScalar(0.5 * t), btScalar(0.5 * Lp)));
        auto d_shape = std::make_unique<btBoxShape>(btVector3(btScalar(0.5 * w), btScalar(0.5 * t), btScalar(0.5 * Ld)));
        btVector3 Ip, Id;
        p_shape->calculateLocalInertia(btScalar(m_f), Ip);
        d_shape->calculateLocalInertia(btScalar(m_f), Id);
        // Reflected actuator inertia ("armature") about the hinge axis. Without it the joint
        // rows of a light two-link chain converge so slowly that 10-20 iterations let the distal
        // stop be overrun by a radian (measured); real geared fingers carry such inertia too.
        Ip.setX(Ip.x() + btScalar(config_.finger_armature_kgm2));
        Id.setX(Id.x() + btScalar(config_.finger_armature_kgm2));
        const Eigen::Vector3d pivot_G = proximal_hinge_G(g, side);
        gripper_->setupRevolute(prox, btScalar(m_f), Ip, kPalmLink, same, axis, to_bt(pivot_G - palm_com_G),
                                btVector3(0, 0, btScalar(0.5 * Lp)), true);
        gripper_->setupRevolute(dist, btScalar(m_f), Id, prox, same, axis, btVector3(0, 0, btScalar(0.5 * Lp)),
                                btVector3(0, 0, btScalar(0.5 * Ld)), true);
        p_shape->setMargin(btScalar(config_.collision_margin_m));
        d_shape->setMargin(btScalar(config_.collision_margin_m));
        add_collider(prox, static_cast<btPolyhedralConvexShape*>(keep(std::move(p_shape))), kRoleFinger, kGroupGripper, kGroupStatic | kGroupObject,
                     config_.finger_friction);
        add_collider(dist, static_cast<btPolyhedralConvexShape*>(keep(std::move(d_shape))), kRoleFinger, kGroupGripper, kGroupStatic | kGroupObject,
                     config_.finger_friction);
        FingerJoint jp;
        jp.link = prox;
        jp.close_speed = config_.underactuated_close_speed_radps;
        jp.max_impulse = tau_p * dt;
        fingers_.push_back(jp);
        FingerJoint jd;
        jd.link = dist;
        jd.close_speed = config_.distal_speed_ratio * config_.underactuated_close_speed_radps;
        jd.max_impulse = tau_d * dt;
        fingers_.push_back(jd);
        limits_.push_back({prox, 0.0, config_.proximal_max_angle_rad});
        limits_.push_back({dist, 0.0, config_.distal_max_angle_rad});
      }
    }
    gripper_->finalizeMultiDof();
    world_->addMultiBody(gripper_.get());

    // Gantry motors: track a position and velocity target with a force limit.
    for (int i = 0; i < 2; ++i) {
      auto motor = std::make_unique<btMultiBodyJointMotor>(gripper_.get(), i == 0 ? kLiftLink : kPalmLink, 0.0,
                                                           btScalar(config_.gantry_max_force_n * dt));
      gantry_[i] = motor.get();
      add_constraint(std::move(motor));
    }
    for (auto& j : fingers_) {
      gripper_->setJointPos(j.link, btScalar(j.open_position));
      auto motor = std::make_unique<btMultiBodyJointMotor>(gripper_.get(), j.link, 0.0, btScalar(j.max_impulse));
      j.motor = motor.get();
      add_constraint(std::move(motor));
    }
    if (config_.couple_fingers) {
      // One actuator for both fingers through a symmetric linkage (the 2F-85's, a single-motor
      // hand's): q_left = q_right. Without it, two force-saturated motors let a sideways tug
      // carry the object and both fingers off together.
      const int a = fingers_[0].link, b = fingers_[parallel ? 1 : 2].link;
      auto gear = std::make_unique<btMultiBodyGearConstraint>(gripper_.get(), a, gripper_.get(), b, btVector3(0, 0, 0),
                                                              btVector3(0, 0, 0), btMatrix3x3::getIdentity(),
                                                              btMatrix3x3::getIdentity());
      gear->setGearRatio(-1.0);  // rows: qdot_a + ratio qdot_b = 0
      gear->setErp(0.2);
      gear->setMaxAppliedImpulse(btScalar(config_.gantry_max_force_n * dt));
      add_constraint(std::move(gear));
    }
    for (const auto& l : limits_) {
      add_constraint(std::make_unique<btMultiBodyJointLimitConstraint>(gripper_.get(), l.link, btScalar(l.lower),
                                                                       btScalar(l.upper)));
    }
    hold_fingers_open();
    set_gantry(0.0, 0.0, 0.0, 0.0);
    update_gripper_transforms();
  }

  /// The under-actuated hand in maximal coordinates (rigid_gripper.hpp): a kinematic palm on
  /// the gantry's path, hinged rigid phalanges, fewer iterations (its contact rows start from
  /// the last step's impulses).
  void add_rigid_gripper(const GripperModel& g, const Eigen::Isometry3d& T_world_base) {
    RigidGripperSpec spec = rigid_gripper_spec(config_);
    spec.group = kGroupGripper;
    spec.mask = kGroupStatic | kGroupObject;
    auto dress = [this](btCollisionObject& part, btPolyhedralConvexShape& shape, bool finger) {
      dress_part(part, shape, finger ? kRoleFinger : kRolePalm, config_.finger_friction);
    };
    rigid_ = std::make_unique<RigidGripper>(*world_, spec, g, T_world_base, dress);
    lift_axis_base_ = rigid_->lift_axis_base();
    for (int l = RigidGripper::kFirstFingerLink; l < RigidGripper::kLinks; ++l) {
      FingerJoint j;
      j.link = l;
      j.close_speed = rigid_->close_speed(l);
      fingers_.push_back(j);
    }
    btContactSolverInfo& info = world_->getSolverInfo();
    info.m_numIterations = config_.rigid_solver_iterations;
    // Two friction directions a point (the multibody rows' cone has both): with one, Bullet's
    // default, a still contact resists sliding along one arbitrary tangent only.
    info.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;
  }

  /// Gantry targets: lift along world +z and approach along z_G from the base [m, m/s].
  void set_gantry(double lift_m, double lift_mps, double approach_m, double approach_mps) {
    if (rigid_) {
      rigid_->set_palm_path(lift_m, approach_m);  // the path itself: Bullet derives the speed
      return;
    }
    gantry_[0]->setPositionTarget(btScalar(lift_m), btScalar(config_.gantry_gain));
    gantry_[0]->setVelocityTarget(btScalar(lift_mps), 1.0);
    gantry_[1]->setPositionTarget(btScalar(approach_m), btScalar(config_.gantry_gain));
    gantry_[1]->setVelocityTarget(btScalar(approach_mps), 1.0);
  }
  double approach_position() const { return joint_position(kPalmLink); }

  /// Smallest distance [m] (capped at search_m) from the volumes the gripper's colliders sweep
  /// while the palm translates from where it is to `approach_end_m` along z_G, to the table,
  /// the obstacles and the object where they are now; `clear` when every collider clears them
  /// by `required_m` and by its contact breaking threshold (no point of its manifolds can form).
  /// margin_m: the smallest collider's clearance less what it needs, max(required_m, its
  /// breaking threshold) (clear: >= 0).
  struct SweepClearance {
    double clearance_m;
    bool clear;
    double margin_m;
  };
  SweepClearance approach_clearance(double approach_end_m, double required_m, double search_m) const {
    const btVector3 travel_world = to_bt(T_world_base_.linear().col(2) * (approach_end_m - approach_position()));
    // Every collision object of the world by its role, whatever body carries it.
    const btCollisionObjectArray& objects = world_->getCollisionObjectArray();
    std::vector<ClearanceObstacle> world;
    for (int i = 0; i < objects.size(); ++i) {
      const int role = objects[i]->getUserIndex();
      if (role == kRoleStatic || role == kRoleObject) world.push_back({objects[i]->getCollisionShape(), objects[i]->getWorldTransform()});
    }
    SweepClearance out{search_m, true, search_m};
    for (int i = 0; i < objects.size(); ++i) {
      const btCollisionObject* col = objects[i];
      if (col->getUserIndex() != kRolePalm && col->getUserIndex() != kRoleFinger) continue;
      if (col->getCollisionShape()->getShapeType() != BOX_SHAPE_PROXYTYPE) return {0.0, false, -1.0};  // not measured: simulate
      const auto* box = static_cast<const btBoxShape*>(col->getCollisionShape());
      const double d = hull_clearance_m(
          swept_box_corners(box->getHalfExtentsWithMargin(), col->getWorldTransform(), travel_world), world, search_m);
      const double breaking_m = box->getContactBreakingThreshold(gContactBreakingThreshold);
      out.clearance_m = std::min(out.clearance_m, d);
      out.clear = out.clear && d >= std::max(required_m, breaking_m);
      out.margin_m = std::min(out.margin_m, d - std::max(required_m, breaking_m));
    }
    return out;
  }
  /// Upper bound of the speed [m/s] of any point of the object (centre of mass speed plus
  /// angular speed x the radius of its bounding sphere about the centre of mass).
  double object_speed_bound_mps() const {
    btVector3 centre;
    btScalar radius;
    object_->getCollisionShape()->getBoundingSphere(centre, radius);
    return object_->getLinearVelocity().length() + object_->getAngularVelocity().length() * (centre.length() + radius);
  }
  /// The multibody's links and colliders where its joint positions now put them.
  void update_gripper_transforms() {
    btAlignedObjectArray<btQuaternion> q_scratch;
    btAlignedObjectArray<btVector3> v_scratch;
    gripper_->forwardKinematics(q_scratch, v_scratch);
    gripper_->updateCollisionObjectWorldTransforms(q_scratch, v_scratch);
  }
  /// The palm at rest at `approach_m` along z_G, gantry targets there: the state a clear
  /// approach ends in, without simulating it.
  void place_palm_at_rest(double approach_m) {
    if (rigid_) return rigid_->place_at_rest(approach_m);
    gripper_->setJointPos(kPalmLink, btScalar(approach_m));
    for (int l = 0; l < gripper_->getNumLinks(); ++l) gripper_->setJointVel(l, 0);
    set_gantry(0.0, 0.0, approach_m, 0.0);
    update_gripper_transforms();
  }
  /// Where the simulated approach has the palm after `steps` steps of its schedule (targets
  /// i dt speed_mps, i = 1, 2, ...): the kinematic palm is on its path, at the last target; the
  /// multibody's servo (velocity row v + gain (target - q) / dt) has its fixed point one step
  /// ahead, at the next target (after a start-up lag that shrinks by 1 - gain a step).
  double approach_position_after(int steps, double dt, double speed_mps) const {
    return (rigid_ ? steps : steps + 1) * dt * speed_mps;
  }
  /// The palm where the simulated approach has it after `steps` steps at speed_mps along z_G
  /// (approach_position_after), moving, its gantry targets those of that step; the fingers
  /// carried along as they are. The state a clear prefix of the approach ends in.
  void place_palm_moving(int steps, double dt, double speed_mps) {
    const double q_m = approach_position_after(steps, dt, speed_mps);
    if (rigid_) return rigid_->place_moving(q_m, speed_mps);
    gripper_->setJointPos(kPalmLink, btScalar(q_m));
    gripper_->setJointVel(kPalmLink, btScalar(speed_mps));
    set_gantry(0.0, 0.0, steps * dt * speed_mps, speed_mps);  // as the approach loop sets them
    update_gripper_transforms();
  }
  /// Palm (grasp-frame origin) displacement from the base, base axes [m].
  Eigen::Vector3d gantry_displacement_base() const {
    return lift_axis_base_ * joint_position(kLiftLink) + Eigen::Vector3d::UnitZ() * joint_position(kPalmLink);
  }

  void hold_fingers_open() {
    if (rigid_) return rigid_->hold_open();
    for (auto& j : fingers_) {
      j.motor->setPositionTarget(btScalar(j.open_position), 0.3);
      j.motor->setVelocityTarget(0.0, 1.0);
    }
  }
  void close_fingers() {
    if (rigid_) return rigid_->close();
    for (auto& j : fingers_) {
      j.motor->setPositionTarget(0.0, 0.0);  // pure velocity control, force-limited
      j.motor->setVelocityTarget(btScalar(j.close_speed), 1.0);
    }
  }
  /// The finger joints' positions, in closing order [m or rad].
  std::vector<double> finger_positions() const {
    std::vector<double> q;
    for (const auto& j : fingers_) q.push_back(joint_position(j.link));
    return q;
  }
  /// True when every finger joint has moved less than `fraction` x its commanded speed x
  /// `window_s` since `q_then` (its mean speed over the window is below that fraction). The mean,
  /// not the speed of one step: a strong hand's phalanx pressed on the object vibrates by more
  /// than 5 % of its closing speed from step to step while it makes no progress.
  bool fingers_stalled_since(const std::vector<double>& q_then, double fraction, double window_s) const {
    for (std::size_t k = 0; k < fingers_.size(); ++k) {
      const double moved = std::abs(joint_position(fingers_[k].link) - q_then[k]);
      if (moved > fraction * std::abs(fingers_[k].close_speed) * window_s) return false;
    }
    return true;
  }

  void step() {
    if (rigid_) rigid_->before_step();
    world_->stepSimulation(btScalar(config_.time_step_s), 0, btScalar(config_.time_step_s));
  }
  /// A step's solver iterations stop once one iteration changes the impulses by less than this,
  /// squared and summed over the rows (Bullet's least-squares residual; 0: always all iterations).
  void set_residual_threshold(double r) { world_->getSolverInfo().m_leastSquaresResidualThreshold = btScalar(r); }

  /// Contact points in all manifolds (each one becomes a normal and two friction rows of the solver).
  int manifold_points() const {
    int n = 0;
    for (int m = 0, k = dispatcher_->getNumManifolds(); m < k; ++m) n += dispatcher_->getManifoldByIndexInternal(m)->getNumContacts();
    return n;
  }
  int manifold_count() const { return dispatcher_->getNumManifolds(); }
  long solver_hidden_points() const { return world_->hidden_points(); }

  /// Contact points between objects of roles in `a` and roles in `b` closer than `distance`.
  int count_contacts(int role_mask_a, int role_mask_b, double distance) const {
    int n = 0;
    const int manifolds = dispatcher_->getNumManifolds();
    for (int m = 0; m < manifolds; ++m) {
      const btPersistentManifold* pm = dispatcher_->getManifoldByIndexInternal(m);
      const int r0 = 1 << pm->getBody0()->getUserIndex(), r1 = 1 << pm->getBody1()->getUserIndex();
      if (!((r0 & role_mask_a && r1 & role_mask_b) || (r1 & role_mask_a && r0 & role_mask_b))) continue;
      for (int c = 0; c < pm->getNumContacts(); ++c) {
        if (pm->getContactPoint(c).getDistance() < distance) ++n;
      }
    }
    return n;
  }

  /// Roles (gripper side, other side) of the first contact closer than `distance` between
  /// `role_mask_a` and `role_mask_b`; false when there is none.
  bool first_contact(int role_mask_a, int role_mask_b, double distance, int* role_a, int* role_b, int* link_a) const {
    const int manifolds = dispatcher_->getNumManifolds();
    for (int m = 0; m < manifolds; ++m) {
      const btPersistentManifold* pm = dispatcher_->getManifoldByIndexInternal(m);
      const btCollisionObject* b0 = pm->getBody0();
      const btCollisionObject* b1 = pm->getBody1();
      if (!(1 << b0->getUserIndex() & role_mask_a)) std::swap(b0, b1);
      if (!(1 << b0->getUserIndex() & role_mask_a) || !(1 << b1->getUserIndex() & role_mask_b)) continue;
      for (int c = 0; c < pm->getNumContacts(); ++c) {
        if (pm->getContactPoint(c).getDistance() < distance) {
          *role_a = b0->getUserIndex();
          *role_b = b1->getUserIndex();
          *link_a = link_index(*b0);
          return true;
        }
      }
    }
    return false;
  }

  Eigen::Isometry3d T_world_link(int link) const { return to_eigen(link_object(link).getWorldTransform()); }
  /// The grasp frame carried by the palm (what the object's slip is measured against).
  Eigen::Isometry3d T_world_palm_grasp() const {
    Eigen::Isometry3d T = T_world_base_;
    T.translation() += T_world_base_.linear() * gantry_displacement_base();
    return T;
  }

  double joint_position(int link) const { return rigid_ ? rigid_->joint_position(link) : gripper_->getJointPos(link); }
  /// The collision box of a gripper link as simulated: pose, full size including the margin.
  ColliderBox collider_box(int link) const {
    const btCollisionObject& col = link_object(link);
    const auto* box = static_cast<const btBoxShape*>(col.getCollisionShape());
    ColliderBox b;
    b.name = link == kPalmLink ? "palm" : "finger_link_" + std::to_string(link - kFirstFingerLink);
    b.T_base_box = T_world_base_.inverse() * to_eigen(col.getWorldTransform());
    b.size_m = 2.0 * to_eigen(box->getHalfExtentsWithMargin());
    return b;
  }
  int link_count() const { return rigid_ ? RigidGripper::kLinks : gripper_->getNumLinks(); }
  btRigidBody* object() { return object_; }

 private:
  struct Limit {
    int link;
    double lower, upper;
  };

  /// The link of a gripper part (multibody link collider or rigid part), or -1.
  static int link_index(const btCollisionObject& o) {
    if (const auto* link = btMultiBodyLinkCollider::upcast(&o)) return link->m_link;
    const int role = o.getUserIndex();
    return role == kRolePalm || role == kRoleFinger ? RigidGripper::link_of(o) : -1;
  }
  const btCollisionObject& link_object(int link) const {
    return rigid_ ? rigid_->part(link) : *gripper_->getLink(link).m_collider;
  }

  /// The surface of a gripper part, whichever model carries it.
  void dress_part(btCollisionObject& col, btPolyhedralConvexShape& shape, Role role, double friction) {
    if (config_.polyhedral_contact_max_vertices > 0) shape.initializePolyhedralFeatures();
    col.setCollisionShape(&shape);
    col.setUserIndex(role);
    col.setFriction(btScalar(friction));
    // Soft finger: Bullet combines spinning friction as s_a mu_b + s_b mu_a, so with none on
    // the object each finger contact point resists torsion up to (2/3) r mu_object x its normal
    // force: a uniformly pressed disc of the declared patch radius.
    if (role == kRoleFinger) {
      col.setSpinningFriction(btScalar(2.0 / 3.0 * config_.finger_patch_radius_m * friction));
    }
    // Friction anchors keep the grip under shaking (shared/notes/bullet.md).
    col.setCollisionFlags(col.getCollisionFlags() | btCollisionObject::CF_HAS_FRICTION_ANCHOR);
    col.setActivationState(DISABLE_DEACTIVATION);
  }

  void add_collider(int link, btPolyhedralConvexShape* shape, Role role, int group, int mask, double friction) {
    auto col = std::make_unique<btMultiBodyLinkCollider>(gripper_.get(), link);
    dress_part(*col, *shape, role, friction);
    world_->addCollisionObject(col.get(), group, mask);
    gripper_->getLink(link).m_collider = col.get();
    colliders_.push_back(std::move(col));
  }
  void add_constraint(std::unique_ptr<btMultiBodyConstraint> c) {
    world_->addMultiBodyConstraint(c.get());
    constraints_.push_back(std::move(c));
  }

  const CheckConfig& config_;
  std::unique_ptr<btDefaultCollisionConfiguration> collision_config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<SeparatedPairs> separated_pairs_;  // outlives the world: its pairs' algorithms use it
  std::unique_ptr<TableContact> table_contact_;      // likewise
  std::unique_ptr<btDbvtBroadphase> broadphase_;
  std::unique_ptr<btMultiBodyConstraintSolver> solver_;
  std::unique_ptr<GraspWorld> world_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btTriangleMesh>> meshes_;
  std::vector<std::unique_ptr<btRigidBody>> bodies_;
  std::unique_ptr<btMultiBody> gripper_;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders_;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints_;
  std::vector<FingerJoint> fingers_;
  std::vector<Limit> limits_;
  btMultiBodyJointMotor* gantry_[2] = {nullptr, nullptr};  // lift, approach
  Eigen::Vector3d lift_axis_base_ = Eigen::Vector3d::UnitZ();
  btRigidBody* object_ = nullptr;
  std::shared_ptr<const ObjectShapes> object_shapes_;  // shared, outlives this world's bodies
  std::unique_ptr<RigidGripper> rigid_;  // the under-actuated hand as rigid bodies, or null
  Eigen::Isometry3d T_object_body_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_world_base_ = Eigen::Isometry3d::Identity();
};

/// Why a gripper cannot be simulated, or empty.
std::string gripper_problem(const GripperModel& g) {
  std::ostringstream o;
  if (!(g.finger_thickness_m > 0)) o << "finger_thickness_m = " << g.finger_thickness_m << " must be > 0; ";
  if (!(g.palm_size_m.minCoeff() > 0)) o << "palm_size_m has a non-positive edge; ";
  if (!(g.max_grip_force_n > 0)) o << "max_grip_force_n = " << g.max_grip_force_n << " must be > 0; ";
  if (g.finger_count != 2 && g.finger_count != 3) {
    o << "finger_count = " << g.finger_count << " (2 or 3 fingers are simulated); ";
  }
  if (g.type == GripperType::parallel_jaw) {
    if (!(g.max_opening_m > 0)) o << "parallel jaw max_opening_m = " << g.max_opening_m << " must be > 0; ";
    if (!(g.finger_depth_m > 0)) o << "parallel jaw finger_depth_m = " << g.finger_depth_m << " must be > 0; ";
  } else {
    if (!(g.max_opening_m > 0)) o << "under-actuated max_opening_m = " << g.max_opening_m << " must be > 0; ";
    if (!(g.proximal_length_m > 0)) o << "proximal_length_m = " << g.proximal_length_m << " must be > 0; ";
    if (!(g.distal_length_m > 0)) o << "distal_length_m = " << g.distal_length_m << " must be > 0; ";
    if (!(g.width_m > 0) && !(g.palm_size_m.x() > 0)) o << "width_m must be > 0; ";
  }
  return o.str();
}

/// What the approach's swept volume must clear everything by [m]: `approach_skip_clearance_m`,
/// any positive `approach_contact_tolerance_m`, and how far the object could move at its present
/// speed over the approach (`approach_s`).
double approach_required_clearance_m(const CheckConfig& config, const Sim& sim, double approach_s) {
  return config.approach_skip_clearance_m + std::max(0.0, config.approach_contact_tolerance_m) +
         sim.object_speed_bound_mps() * approach_s;
}

/// True when the volume every gripper collider sweeps on the approach (the palm translating
/// along z_G from the pre-grasp pose to the grasp) clears the table, the obstacles and the object
/// by approach_required_clearance_m. Records the measured clearance (capped at 0.1 m) as
/// `approach_clearance_m`.
bool approach_sweep_is_clear(const CheckConfig& config, const Sim& sim, double approach_s, Diagnostics& diag) {
  if (!(config.approach_skip_clearance_m > 0)) return false;
  const auto sweep =
      sim.approach_clearance(config.pregrasp_offset_m, approach_required_clearance_m(config, sim, approach_s), 0.1);
  diag.values["approach_clearance_m"] = sweep.clearance_m;
  return sweep.clear;
}

/// How many steps of the approach's schedule (palm targets i dt approach_speed_mps, moving) can
/// be skipped: the most after which the palm, where the simulated approach has it, has swept a
/// volume that clears everything as approach_sweep_is_clear asks, and is still moving (at most
/// `moving_steps` - 1). Records the clearance tests it took.
int approach_clear_prefix_steps(const CheckConfig& config, const Sim& sim, double approach_s, double dt,
                                int moving_steps, Diagnostics& diag) {
  const double step_m = dt * config.approach_speed_mps;
  if (!(config.approach_skip_clearance_m > 0)) return 0;
  const double required_m = approach_required_clearance_m(config, sim, approach_s);
  const double start_m = sim.approach_position();
  const auto prefix = clear_prefix(
      [&](double travel_m) { return sim.approach_clearance(start_m + travel_m, required_m, 0.1).margin_m; },
      config.pregrasp_offset_m - start_m, step_m);  // whole steps are skipped
  diag.values["approach_prefix_tests"] = prefix.tests;
  diag.values["approach_required_clearance_m"] = required_m;
  int k = std::min(moving_steps - 1, static_cast<int>(std::floor((start_m + prefix.travel_m) / step_m)) + 1);
  while (k > 0 && sim.approach_position_after(k, dt, config.approach_speed_mps) > start_m + prefix.travel_m) --k;
  return k;
}

CheckResult invalid(const std::string& message) {
  CheckResult r;
  r.status = Status::invalid_input;
  r.message = "bullet_check: " + message;
  return r;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// The protocol
// ---------------------------------------------------------------------------------------------

std::vector<ColliderBox> gripper_collision_boxes(const CheckConfig& config, const GripperModel& gripper,
                                                 double opening_m) {
  if (const std::string problem = gripper_problem(gripper); !problem.empty()) {
    throw Error("bullet_check: gripper '" + gripper.name + "': " + problem);
  }
  Sim sim(config);
  Grasp grasp;
  grasp.opening_width_m = opening_m;
  // Base at the grasp pose with no pre-grasp offset: link poses are then in the grasp frame.
  sim.add_gripper(gripper, grasp, Eigen::Isometry3d::Identity());
  std::vector<ColliderBox> boxes;
  for (int l = kPalmLink; l < sim.link_count(); ++l) boxes.push_back(sim.collider_box(l));
  return boxes;
}

RigidGripperSpec rigid_gripper_spec(const CheckConfig& c) {
  RigidGripperSpec spec;
  spec.time_step_s = c.time_step_s;
  spec.margin_m = c.collision_margin_m;
  spec.finger_link_mass_kg = c.finger_link_mass_kg;
  spec.finger_armature_kgm2 = c.finger_armature_kgm2;
  spec.close_speed_radps = c.underactuated_close_speed_radps;
  spec.distal_speed_ratio = c.distal_speed_ratio;
  spec.distal_torque_ratio = c.distal_torque_ratio;
  spec.proximal_max_angle_rad = c.proximal_max_angle_rad;
  spec.distal_max_angle_rad = c.distal_max_angle_rad;
  spec.couple_fingers = c.couple_fingers;
  spec.coupling_max_impulse_nms = c.gantry_max_force_n * c.time_step_s;
  spec.joint_warm_start_factor = c.rigid_joint_warm_start;
  return spec;
}

void prepare_scene(const CheckConfig& config, const Scene& scene) {
  if (scene.target_object < 0 || scene.target_object >= static_cast<int>(scene.objects.size())) return;
  (void)cached_decomposition(scene.objects[static_cast<std::size_t>(scene.target_object)].model, config.decomposition);
}

CheckResult run_check(const CheckConfig& config, const CheckRequest& request, Rng& rng) {
  using Clock = std::chrono::steady_clock;
  auto seconds_since = [](Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  try {
    if (!request.scene) return invalid("no scene (CheckRequest::scene is null)");
    if (!request.grasp) return invalid("no grasp (CheckRequest::grasp is null)");
    if (!request.gripper) return invalid("no gripper (CheckRequest::gripper is null)");
    const Scene& scene = *request.scene;
    if (request.object_index < 0 || static_cast<std::size_t>(request.object_index) >= scene.objects.size()) {
      return invalid("object_index " + std::to_string(request.object_index) + " is out of range: the scene '" +
                     scene.name + "' has " + std::to_string(scene.objects.size()) + " objects");
    }
    const SceneObject& target = scene.objects[request.object_index];
    if (!(target.model.mass_kg > 0)) {
      return invalid("object '" + target.model.name + "' has mass_kg = " + std::to_string(target.model.mass_kg));
    }
    if (target.model.convex_pieces_object.empty() && target.model.mesh_object.triangles.empty()) {
      return invalid("object '" + target.model.name + "' has neither a mesh nor convex pieces");
    }
    const GripperModel& gripper = *request.gripper;
    if (const std::string problem = gripper_problem(gripper); !problem.empty()) {
      return invalid("gripper '" + gripper.name + "': " + problem);
    }
    if (!request.grasp->T_world_grasp.matrix().allFinite()) return invalid("the grasp pose is not finite");

    CheckResult result;
    Diagnostics& diag = result.diagnostics;
    const double dt = config.time_step_s;
    auto steps_for = [dt](double duration_s) { return static_cast<int>(std::ceil(duration_s / dt - 1e-9)); };

    // Seeded perturbation of the grasp (robustness trials). Six draws always, so the stream
    // consumed does not depend on the noise settings; the Rng's fixed-algorithm normal, so the
    // same seed gives the same perturbation with every standard library.
    Eigen::Vector3d dp, da;
    for (int i = 0; i < 3; ++i) dp[i] = standard_normal(rng);
    for (int i = 0; i < 3; ++i) da[i] = standard_normal(rng);
    Eigen::Isometry3d T_world_grasp = request.grasp->T_world_grasp;
    T_world_grasp.linear() = Eigen::Quaterniond(T_world_grasp.linear()).normalized().toRotationMatrix();
    T_world_grasp.translation() += config.position_noise_m * dp;
    if (config.angle_noise_rad > 0) {
      const Eigen::Vector3d rot = config.angle_noise_rad * da;
      if (rot.norm() > 0) T_world_grasp.linear() = T_world_grasp.linear() * Eigen::AngleAxisd(rot.norm(), rot.normalized()).toRotationMatrix();
    }

    // ---- World.
    const auto t_setup = Clock::now();
    const auto decomposition = cached_decomposition(target.model, config.decomposition);
    Sim sim(config);
    if (scene.table) sim.add_table(*scene.table);
    for (const auto& ob : scene.obstacles) {
      if (ob.mesh) {
        sim.add_static_mesh(*ob.mesh, ob.T_world_obstacle, 0.8);
      } else if (ob.box_size_m.minCoeff() > 0) {
        sim.add_static_box(ob.box_size_m, ob.T_world_obstacle, 0.8);
      }
    }
    // The other scene objects are obstacles too (static: the check is about the target).
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
      if (static_cast<int>(i) == request.object_index || scene.objects[i].model.mesh_object.triangles.empty()) continue;
      sim.add_static_mesh(scene.objects[i].model.mesh_object, scene.objects[i].T_world_object, scene.objects[i].model.friction);
    }
    sim.add_object(target.model, decomposition, target.T_world_object);
    Eigen::Isometry3d T_world_base = T_world_grasp;
    T_world_base.translation() -= T_world_grasp.linear().col(2) * config.pregrasp_offset_m;
    sim.add_gripper(gripper, *request.grasp, T_world_base);
    diag.values["convex_pieces"] = static_cast<double>(decomposition->pieces_object.size());
    diag.add_time("setup", seconds_since(t_setup));

    // ---- Trace (JSON lines, docs/physics_check.md).
    std::ofstream trace;
    if (!request.trace_file.empty()) {
      trace.open(request.trace_file);
      if (!trace) {
        result.status = Status::error;
        result.message = "bullet_check: cannot write the trace file " + request.trace_file.string();
        return result;
      }
      Json links = Json::array({"palm"}), joints = Json::array({"lift", "approach"});
      for (int l = kFirstFingerLink; l < sim.link_count(); ++l) {
        links.push_back("finger_link_" + std::to_string(l - kFirstFingerLink));
        joints.push_back("finger_joint_" + std::to_string(l - kFirstFingerLink));
      }
      trace << json_line({{"format", "graspbench.physics_trace"}, {"version", 2}, {"object", target.model.name},
                          {"gripper", gripper.name}, {"time_step_s", dt}, {"stride", config.trace_stride},
                          {"links", links}, {"joints", joints}})
            << '\n';
    }
    int step_index = 0;
    double solver_points = 0, manifolds_total = 0;  // sums over steps, for the mean per step
    std::string phase = "settle";
    Eigen::Vector3d object_force_world = Eigen::Vector3d::Zero();
    auto write_frame = [&]() {
      if (trace.is_open() && step_index % config.trace_stride == 0) {
        Json link_poses = Json::array(), q = Json::array();
        for (int l = kPalmLink; l < sim.link_count(); ++l) link_poses.push_back(pose_to_json(sim.T_world_link(l)));
        for (int l = 0; l < sim.link_count(); ++l) q.push_back(json_number(sim.joint_position(l)));
        trace << json_line({{"t", step_index * dt}, {"phase", phase}, {"object", pose_to_json(sim.T_world_object())},
                            {"links", link_poses}, {"q", q}})
              << '\n';
      }
    };
    write_frame();  // the initial state (step 0)
    auto advance = [&]() {
      if (object_force_world.squaredNorm() > 0) sim.object()->applyCentralForce(to_bt(object_force_world));
      sim.step();
      ++step_index;
      const int points = sim.manifold_points();
      solver_points += points;
      manifolds_total += sim.manifold_count();
      // Steps and contact points (each a solver row group) per phase: where the time goes.
      diag.count(phase + "_steps");
      diag.count(phase + "_contact_points", points);
      write_frame();
    };
    const int gripper_roles = (1 << kRolePalm) | (1 << kRoleFinger);
    const int world_roles = (1 << kRoleStatic) | (1 << kRoleObject);
    auto approach_blocked = [&]() {
      int role_gripper = 0, role_world = 0, link = -1;
      if (!sim.first_contact(gripper_roles, world_roles, config.approach_contact_tolerance_m, &role_gripper,
                             &role_world, &link)) {
        return false;
      }
      // Which part hit what, for the record: 1 when the palm (else a finger) hit, and 1 when the
      // object (else the table or an obstacle) was hit.
      diag.values["approach_collision_palm"] = role_gripper == kRolePalm ? 1.0 : 0.0;
      diag.values["approach_collision_object"] = role_world == kRoleObject ? 1.0 : 0.0;
      return true;
    };
    auto finish = [&](CheckOutcome outcome) {
      result.outcome = outcome;
      result.contact_count = sim.count_contacts(1 << kRoleFinger, 1 << kRoleObject, config.contact_distance_m);
      diag.values["steps"] = step_index;
      diag.values["contact_points_per_step"] = step_index > 0 ? solver_points / step_index : 0.0;
      diag.values["manifolds_per_step"] = step_index > 0 ? manifolds_total / step_index : 0.0;
      diag.values["hidden_points_per_step"] =
          step_index > 0 ? static_cast<double>(sim.solver_hidden_points()) / step_index : 0.0;
      diag.values["simulated_s"] = step_index * dt;
      diag.values["table_half_space_tests"] = static_cast<double>(sim.table_contact_counts().half_space);
      diag.values["table_box_tests"] = static_cast<double>(sim.table_contact_counts().bullet);
      diag.values["separated_pairs_skipped"] = static_cast<double>(sim.separated_pair_counts().skipped);
      diag.values["separated_pairs_held"] = static_cast<double>(sim.separated_pair_counts().held);
      diag.values["separated_pairs_unproved"] = static_cast<double>(sim.separated_pair_counts().unproved);
      return result;
    };

    // ---- Settle and approach: the palm moves from the pre-grasp pose to the grasp along z_G.
    // Nothing touches the gripper here (a touch ends the check), and the resting object's rows
    // converge to 1e-14 within 30 iterations: stop once converged.
    auto t_phase = Clock::now();
    sim.set_residual_threshold(config.free_motion_residual);
    for (int i = 0, n = steps_for(config.settle_duration_s); i < n; ++i) {
      advance();
      if (approach_blocked()) {
        diag.add_time("settle", seconds_since(t_phase));
        diag.values["approach_collision_at_m"] = 0.0;
        return finish(CheckOutcome::approach_collision);
      }
    }
    diag.add_time("settle", seconds_since(t_phase));
    t_phase = Clock::now();
    phase = "approach";
    {
      const double travel_s = config.pregrasp_offset_m / config.approach_speed_mps;
      const int n = steps_for(travel_s) + steps_for(0.05);  // + 50 ms to come to rest on target
      // A clear sweep cannot touch anything, so the approach would change nothing but the palm's
      // place: put it there at rest (docs/physics_check.md, "Speed work (session 4)").
      const bool skip = approach_sweep_is_clear(config, sim, n * dt, diag);
      diag.values["approach_skipped"] = skip ? 1.0 : 0.0;
      const double start_m = sim.approach_position();
      // Else the clear prefix of the sweep, likewise: the palm is put where, and as, the
      // simulated approach would have it there, and the rest is simulated as before.
      const int skipped_steps = skip ? n : approach_clear_prefix_steps(config, sim, n * dt, dt, steps_for(travel_s), diag);
      if (skip) {
        sim.place_palm_at_rest(config.pregrasp_offset_m);
      } else if (skipped_steps > 0) {
        sim.place_palm_moving(skipped_steps, dt, config.approach_speed_mps);
      }
      diag.values["approach_steps_saved"] = skipped_steps;
      diag.values["approach_skipped_m"] = sim.approach_position() - start_m;
      for (int i = skipped_steps + 1; i <= n && !skip; ++i) {
        const double s = std::min(i * dt * config.approach_speed_mps, config.pregrasp_offset_m);
        const double v = s < config.pregrasp_offset_m ? config.approach_speed_mps : 0.0;
        sim.set_gantry(0.0, 0.0, s, v);
        advance();
        if (approach_blocked()) {
          diag.add_time("approach", seconds_since(t_phase));
          diag.values["approach_collision_at_m"] = sim.approach_position();
          return finish(CheckOutcome::approach_collision);
        }
      }
    }
    diag.add_time("approach", seconds_since(t_phase));

    // ---- Close: force-limited motors until every finger joint stalls.
    t_phase = Clock::now();
    phase = "close";
    sim.close_fingers();
    // Grasping contacts never converge to a small residual (it levels off near 3e-3 after about
    // ten iterations, measured): every iteration from here on.
    sim.set_residual_threshold(0.0);
    const Eigen::Vector3d object_settled_world = sim.T_world_object().translation();
    double max_push_m = 0.0;  // object displacement from its settled place while closing
    {
      const int n = steps_for(config.max_close_duration_s);
      const int stall_needed = std::max(1, steps_for(config.stall_duration_s));
      const int min_steps = steps_for(0.05);  // motors need a few steps to start moving
      // Finger joint positions of the last stall_needed + 1 steps: slot(i - stall_needed) == slot(i + 1).
      std::vector<std::vector<double>> q_recent(static_cast<std::size_t>(stall_needed) + 1, sim.finger_positions());
      auto slot = [&](int k) { return static_cast<std::size_t>(k % (stall_needed + 1)); };
      bool stalled = false;
      int i = 0;
      for (; i < n; ++i) {
        advance();
        max_push_m = std::max(max_push_m, (sim.T_world_object().translation() - object_settled_world).norm());
        q_recent[slot(i)] = sim.finger_positions();
        stalled = i >= stall_needed &&
                  sim.fingers_stalled_since(q_recent[slot(i + 1)], config.stall_speed_fraction, stall_needed * dt);
        if (i >= min_steps && stalled) break;
      }
      diag.values["close_s"] = (i + 1) * dt;
      diag.values["close_stalled"] = stalled ? 1.0 : 0.0;
    }
    diag.add_time("close", seconds_since(t_phase));
    const int closing_contacts = sim.count_contacts(1 << kRoleFinger, 1 << kRoleObject, config.contact_distance_m);
    diag.values["contacts_after_close"] = closing_contacts;
    diag.values["push_m"] = max_push_m;
    // Fingers that moved the object away and hold nothing pushed it: the grasp touched it.
    if (closing_contacts == 0) return finish(max_push_m > config.push_distance_m ? CheckOutcome::pushed : CheckOutcome::no_contact);

    // Object pose in the palm-carried grasp frame once closed: the slip reference.
    const Eigen::Isometry3d T_grasp_object_closed = sim.T_world_palm_grasp().inverse() * sim.T_world_object();
    // Slip is measured at the object point that sat at the grasp centre when the hand closed:
    // how far the object slid between the fingers. (The object's origin, often at its base far
    // from the fingers, would turn a small pivot into centimetres.)
    const Eigen::Vector3d p_object_grasp_centre = T_grasp_object_closed.inverse().translation();
    auto displacement = [&]() {
      const Eigen::Isometry3d T_now = sim.T_world_palm_grasp().inverse() * sim.T_world_object();
      return (T_now * p_object_grasp_centre).norm();
    };
    int no_contact_steps = 0;
    const int drop_steps = std::max(1, steps_for(config.drop_timeout_s));
    double max_slip = 0.0;
    // One step of lift, shake or hold; true when the object is gone (early exit).
    auto held_step = [&]() {
      advance();
      const int c = sim.count_contacts(1 << kRoleFinger, 1 << kRoleObject, config.contact_distance_m);
      no_contact_steps = c > 0 ? 0 : no_contact_steps + 1;
      const double d = displacement();
      max_slip = std::max(max_slip, d);
      return no_contact_steps >= drop_steps || d >= config.drop_distance_m;
    };
    // Quasi-static early end of a tug or the hold: the object has stopped moving in the palm
    // frame, so the rest of the constant load would change nothing.
    const int settle_window = std::max(1, steps_for(config.settled_window_s));
    const int min_phase_steps = steps_for(config.min_tug_duration_s);
    std::vector<Eigen::Vector3d> recent(static_cast<std::size_t>(settle_window) + 1);
    // A Vector3d, not `auto`: translation() of the temporary transform is a view into it, which
    // dangled once the lambda returned (AddressSanitizer: stack-use-after-scope).
    auto object_in_palm = [&]() -> Eigen::Vector3d {
      return (sim.T_world_palm_grasp().inverse() * sim.T_world_object()).translation();
    };
    auto settled_after = [&](int i) {
      recent[static_cast<std::size_t>(i % (settle_window + 1))] = object_in_palm();
      if (config.settled_motion_m <= 0 || i < std::max(min_phase_steps, settle_window)) return false;
      const Eigen::Vector3d& then = recent[static_cast<std::size_t>((i - settle_window) % (settle_window + 1))];
      return (recent[static_cast<std::size_t>(i % (settle_window + 1))] - then).norm() < config.settled_motion_m;
    };
    int early_steps_saved = 0;
    auto dropped = [&](const char* in_phase, Clock::time_point t0) {
      diag.add_time(in_phase, seconds_since(t0));
      diag.values["drop_time_s"] = step_index * dt;
      result.slip_m = displacement();
      diag.values["max_slip_m"] = max_slip;
      return finish(CheckOutcome::dropped);
    };

    // ---- Lift along world +z with a smooth cubic profile.
    t_phase = Clock::now();
    phase = "lift";
    {
      const int n = steps_for(config.lift_duration_s);
      for (int i = 1; i <= n; ++i) {
        const double u = std::min(1.0, i * dt / config.lift_duration_s);
        const double s = u * u * (3 - 2 * u), ds = 6 * u * (1 - u) / config.lift_duration_s;
        sim.set_gantry(s * config.lift_height_m, ds * config.lift_height_m, config.pregrasp_offset_m, 0.0);
        if (held_step()) return dropped("lift", t_phase);
      }
    }
    diag.add_time("lift", seconds_since(t_phase));
    diag.values["object_lift_m"] = (sim.T_world_object().translation() - target.T_world_object.translation()).z();
    // The slip reference: where the grasp-centre point sits once the hand carries the object.
    // An under-actuated hand keeps closing while it lifts and seats the object towards the palm;
    // that is the grasp forming, not the loads of the protocol pulling the object out.
    const Eigen::Isometry3d T_grasp_object_lifted = sim.T_world_palm_grasp().inverse() * sim.T_world_object();
    diag.values["lift_seating_m"] = displacement();
    auto slip_since_lift = [&]() {
      const Eigen::Isometry3d T_now = sim.T_world_palm_grasp().inverse() * sim.T_world_object();
      return (T_now * p_object_grasp_centre - T_grasp_object_lifted * p_object_grasp_centre).norm();
    };

    // ---- Shake: tugs on the object along each direction (grasp frame), weight x scale.
    t_phase = Clock::now();
    phase = "shake";
    const double tug_n = config.shake_force_scale * target.model.mass_kg * Sim::kGravity;
    for (std::size_t k = 0; k + 2 < config.shake_directions_grasp.size(); k += 3) {
      const Eigen::Vector3d d_G(config.shake_directions_grasp[k], config.shake_directions_grasp[k + 1],
                                config.shake_directions_grasp[k + 2]);
      object_force_world = tug_n * (T_world_grasp.linear() * d_G.normalized());
      for (int i = 0, n = steps_for(config.shake_tug_duration_s); i < n; ++i) {
        if (held_step()) return dropped("shake", t_phase);
        if (settled_after(i)) {
          early_steps_saved += n - 1 - i;
          break;
        }
      }
    }
    object_force_world.setZero();
    diag.add_time("shake", seconds_since(t_phase));

    // ---- Hold.
    t_phase = Clock::now();
    phase = "hold";
    for (int i = 0, n = steps_for(config.hold_duration_s); i < n; ++i) {
      if (held_step()) return dropped("hold", t_phase);
      if (settled_after(i)) {
        early_steps_saved += n - 1 - i;
        break;
      }
    }
    diag.values["settled_steps_saved"] = early_steps_saved;
    diag.add_time("hold", seconds_since(t_phase));

    result.slip_m = slip_since_lift();
    diag.values["max_slip_m"] = max_slip;
    {
      const Eigen::Isometry3d T_now = sim.T_world_palm_grasp().inverse() * sim.T_world_object();
      diag.values["slip_rad"] = Eigen::AngleAxisd(T_now.linear() * T_grasp_object_lifted.linear().transpose()).angle();
    }
    return finish(result.slip_m > config.slip_threshold_m ? CheckOutcome::slipped : CheckOutcome::success);
  } catch (const std::exception& e) {
    CheckResult r;
    r.status = Status::error;
    r.message = std::string("bullet_check: ") + e.what();
    return r;
  }
}

}  // namespace graspbench::bullet_check
