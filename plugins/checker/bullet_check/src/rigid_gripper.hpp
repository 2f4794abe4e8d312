#pragma once
/// \file rigid_gripper.hpp
/// The under-actuated gripper in maximal coordinates (docs/physics_check.md, "Speed work
/// (session 4): the under-actuated hand as rigid bodies"): a kinematic palm moved along the
/// protocol's path, and each finger's proximal and distal phalanx a dynamic box hinged to its
/// parent. Its joint rows (hinges, motors, stops, the finger coupling) and contact rows are
/// rigid-body rows of Bullet's sequential-impulse solver: no Featherstone pass per row, and
/// contact rows warm-started.

#include <graspbench/types.hpp>

#include <btBulletDynamicsCommon.h>

#include <array>
#include <functional>
#include <memory>
#include <vector>

namespace graspbench::bullet_check {

/// One velocity row between two rigid bodies, about unit axes fixed in each body:
/// w_a . axis_a + ratio w_b . axis_b = target [rad/s], with its impulse in [lower, upper]
/// [N m s]. A joint motor (child a, parent b, ratio -1), a joint stop (one-sided bounds) or the
/// symmetric finger coupling, each one row (Bullet's btHingeConstraint shares one row between
/// its motor and its stop and drops the motor's torque limit at the stop).
class AngularRow : public btTypedConstraint {
 public:
  AngularRow(btRigidBody& a, btRigidBody& b, const btVector3& axis_a, const btVector3& axis_b, btScalar ratio);

  /// This step's target and impulse bounds; `active` false: no row this step. The row starts
  /// from `warm_factor` x its last total impulse (clamped to the bounds), applied to the bodies
  /// before the solve: Bullet's solver warm-starts contact rows but starts joint rows at zero.
  void set(bool active, btScalar target_radps, btScalar lower_nms, btScalar upper_nms, btScalar warm_factor);

  void getInfo1(btConstraintInfo1* info) override;
  void getInfo2(btConstraintInfo2* info) override;
  void setParam(int, btScalar, int) override {}
  btScalar getParam(int, int) const override { return 0; }

 private:
  btVector3 axis_a_, axis_b_;
  btScalar ratio_;
  bool active_ = false;
  btScalar target_ = 0, lower_ = 0, upper_ = 0;
  btScalar warm_ = 0;  ///< impulse applied before this step's solve [N m s]
};

/// Warm start of a Bullet joint's rows (a hinge's five): its last total wrench on each body,
/// times the warm-start factor, applied as an impulse before the solve; the rows then solve
/// for the rest. Exact for bilateral rows, whose impulses are unbounded.
class JointWarmStart {
 public:
  explicit JointWarmStart(btTypedConstraint& joint);
  void before_step(btScalar dt, btScalar warm_factor);

 private:
  btTypedConstraint& joint_;
  btJointFeedback feedback_;                  ///< the rows' last residual (force, torque) [N, N m]
  btVector3 pa_{0, 0, 0}, la_{0, 0, 0};      ///< impulse applied to body A, linear and angular
  btVector3 pb_{0, 0, 0}, lb_{0, 0, 0};      ///< the same for body B
};

/// What the rigid gripper takes from the check's configuration [SI units].
struct RigidGripperSpec {
  double time_step_s = 0;
  double margin_m = 0;
  double finger_link_mass_kg = 0;
  double finger_armature_kgm2 = 0;
  double close_speed_radps = 0;       ///< proximal closing speed
  double distal_speed_ratio = 1;      ///< distal closing speed / proximal
  double distal_torque_ratio = 1;     ///< distal torque limit / (tip force x distal length)
  double proximal_max_angle_rad = 0;
  double distal_max_angle_rad = 0;
  bool couple_fingers = true;
  double coupling_max_impulse_nms = 0;  ///< impulse bound of the coupling row per step
  /// Joint rows start from this fraction of their last impulse (0: cold start, Bullet's) [-].
  double joint_warm_start_factor = 0.85;
  int group = 0, mask = 0;              ///< collision filter of every gripper part
};

/// Gives a gripper part its surface (role, friction, spinning friction, anchors, polyhedral
/// features): the same function as for the multibody's colliders. `finger` false: the palm.
using DressPart = std::function<void(btCollisionObject& part, btPolyhedralConvexShape& shape, bool finger)>;

/// The rigid under-actuated gripper in a world. Links are numbered as in the multibody:
/// 1 the palm, 2 + 2 side + {0 proximal, 1 distal} the phalanges; joint 0 is the lift, joint 1 the
/// approach (the palm's commanded path), joints 2..5 the hinge angles.
class RigidGripper {
 public:
  static constexpr int kPalmLink = 1;
  static constexpr int kFirstFingerLink = 2;
  static constexpr int kLinks = kFirstFingerLink + 4;

  RigidGripper(btDiscreteDynamicsWorld& world, const RigidGripperSpec& spec, const GripperModel& gripper,
               const Eigen::Isometry3d& T_world_base, const DressPart& dress);
  ~RigidGripper();
  RigidGripper(const RigidGripper&) = delete;
  RigidGripper& operator=(const RigidGripper&) = delete;

  /// Palm pose for the coming step: the base moved by lift_m along world +z and approach_m along
  /// z_G. Bullet derives the palm's velocity from the change over the step.
  void set_palm_path(double lift_m, double approach_m);
  /// The palm at rest at approach_m along z_G (lift unchanged) and the phalanges carried there
  /// in their present pose, all at rest: the state a clear approach ends in, without simulating it.
  void place_at_rest(double approach_m);
  /// The palm at approach_m on its path moving at speed_mps along z_G (the next
  /// set_palm_path's step gives Bullet that speed), the phalanges carried along in their
  /// present pose, moving with it, one step ahead as Bullet's integration has them: the state a
  /// simulated approach has there, without simulating it.
  void place_moving(double approach_m, double speed_mps);
  /// Updates the motor, stop and coupling rows from the current state; before every step.
  void before_step();
  void hold_open();
  void close();

  /// Joint value of `joint` (see the class comment) [m or rad].
  double joint_position(int joint) const;
  /// Commanded closing speed of finger joint `joint` (2..5) [rad/s].
  double close_speed(int joint) const;
  const btCollisionObject& part(int link) const;
  /// Links 1..5 by their parts' user index 2 (what contact classification reads).
  static int link_of(const btCollisionObject& part) { return part.getUserIndex2(); }
  Eigen::Vector3d lift_axis_base() const { return lift_axis_base_; }

 private:
  struct Joint {
    btRigidBody* parent = nullptr;
    btRigidBody* child = nullptr;
    btVector3 axis_parent;  ///< hinge axis in the parent's frame (= in the child's when open)
    double lower = 0, upper = 0, close_speed = 0, max_impulse = 0;
    AngularRow* motor = nullptr;
    AngularRow* stop_lower = nullptr;
    AngularRow* stop_upper = nullptr;
  };

  btRigidBody* add_body(double mass_kg, const Eigen::Vector3d& size_m, const Eigen::Isometry3d& T_world_body,
                        double armature_x_kgm2, int link, const DressPart& dress);
  void add_joint(Joint j, const Eigen::Vector3d& pivot_parent, const Eigen::Vector3d& pivot_child);
  template <class C>
  C* keep(std::unique_ptr<C> c);
  double angle(const Joint& j) const;

  btDiscreteDynamicsWorld& world_;
  RigidGripperSpec spec_;
  Eigen::Isometry3d T_world_base_;
  Eigen::Vector3d lift_axis_base_;
  Eigen::Isometry3d T_base_palm_;  ///< palm body (box centre) in the base frame at zero displacement
  double lift_m_ = 0, approach_m_ = 0;
  bool closing_ = false;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btDefaultMotionState>> motion_states_;
  std::vector<std::unique_ptr<btRigidBody>> bodies_;
  std::vector<std::unique_ptr<btTypedConstraint>> constraints_;
  std::array<btRigidBody*, kLinks> links_{};
  std::vector<Joint> joints_;  ///< joints 2..5 in link order
  AngularRow* coupling_ = nullptr;
  std::vector<std::unique_ptr<JointWarmStart>> hinge_warm_;
};

}  // namespace graspbench::bullet_check
