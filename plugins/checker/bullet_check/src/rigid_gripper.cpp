#include "rigid_gripper.hpp"

#include <graspbench/gripper_geometry.hpp>

#include <cmath>

namespace graspbench::bullet_check {
namespace {

btVector3 bt(const Eigen::Vector3d& v) { return btVector3(btScalar(v.x()), btScalar(v.y()), btScalar(v.z())); }
btTransform bt(const Eigen::Isometry3d& T) {
  const Eigen::Quaterniond q(T.linear());
  return btTransform(btQuaternion(btScalar(q.x()), btScalar(q.y()), btScalar(q.z()), btScalar(q.w())),
                     bt(T.translation()));
}
Eigen::Isometry3d translation(const Eigen::Vector3d& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = p;
  return T;
}

// Stops and the coupling correct this fraction of their position error per step, as the
// multibody's joint-limit and gear constraints do (Bullet's erp 0.2).
constexpr double kErp = 0.2;
// The multibody motor's hold-open gain: fraction of the angle error corrected per step.
constexpr double kHoldGain = 0.3;
// Rolling friction of a finger part [m]. Bullet adds a rigid contact's torsional (soft-finger)
// row only when the combined rolling coefficient is positive, and then two rolling rows with it;
// the parts' anisotropic rolling friction of zero removes those two (their axes scale to zero),
// so this value only switches the torsional row on. A pad's resistance to rolling comes from
// its patch's several points, as in the multibody model, which has no rolling rows either.
constexpr double kFingerRollingFriction_m = 1e-6;

}  // namespace

AngularRow::AngularRow(btRigidBody& a, btRigidBody& b, const btVector3& axis_a, const btVector3& axis_b,
                       btScalar ratio)
    : btTypedConstraint(MAX_CONSTRAINT_TYPE, a, b), axis_a_(axis_a), axis_b_(axis_b), ratio_(ratio) {}

void AngularRow::set(bool active, btScalar target_radps, btScalar lower_nms, btScalar upper_nms,
                     btScalar warm_factor) {
  // The last step's total: what was applied before its solve plus what its row added.
  const btScalar last = active_ ? warm_ + m_appliedImpulse : btScalar(0);
  active_ = active;
  target_ = target_radps;
  warm_ = active ? btMin(btMax(warm_factor * last, lower_nms), upper_nms) : btScalar(0);
  lower_ = lower_nms - warm_;
  upper_ = upper_nms - warm_;
  m_appliedImpulse = 0;
  if (warm_ != 0) {
    m_rbA.applyTorqueImpulse(m_rbA.getWorldTransform().getBasis() * axis_a_ * warm_);
    m_rbB.applyTorqueImpulse(m_rbB.getWorldTransform().getBasis() * axis_b_ * (ratio_ * warm_));
  }
}

JointWarmStart::JointWarmStart(btTypedConstraint& joint) : joint_(joint) {
  joint_.setJointFeedback(&feedback_);
  feedback_.m_appliedForceBodyA.setZero();
  feedback_.m_appliedTorqueBodyA.setZero();
  feedback_.m_appliedForceBodyB.setZero();
  feedback_.m_appliedTorqueBodyB.setZero();
}

void JointWarmStart::before_step(btScalar dt, btScalar warm_factor) {
  pa_ = warm_factor * (pa_ + feedback_.m_appliedForceBodyA * dt);
  la_ = warm_factor * (la_ + feedback_.m_appliedTorqueBodyA * dt);
  pb_ = warm_factor * (pb_ + feedback_.m_appliedForceBodyB * dt);
  lb_ = warm_factor * (lb_ + feedback_.m_appliedTorqueBodyB * dt);
  btRigidBody& a = joint_.getRigidBodyA();
  btRigidBody& b = joint_.getRigidBodyB();
  a.applyCentralImpulse(pa_);
  a.applyTorqueImpulse(la_);
  b.applyCentralImpulse(pb_);
  b.applyTorqueImpulse(lb_);
}

void AngularRow::getInfo1(btConstraintInfo1* info) {
  info->m_numConstraintRows = active_ ? 1 : 0;
  info->nub = active_ ? 1 : 0;
}

void AngularRow::getInfo2(btConstraintInfo2* info) {
  const btVector3 a = m_rbA.getWorldTransform().getBasis() * axis_a_;
  const btVector3 b = m_rbB.getWorldTransform().getBasis() * axis_b_ * ratio_;
  for (int k = 0; k < 3; ++k) {
    info->m_J1angularAxis[k] = a[k];
    info->m_J2angularAxis[k] = b[k];
  }
  // The solver's row error: the wanted relative velocity (convertJoint subtracts the current).
  info->m_constraintError[0] = target_;
  info->m_lowerLimit[0] = lower_;
  info->m_upperLimit[0] = upper_;
}

template <class C>
C* RigidGripper::keep(std::unique_ptr<C> c) {
  C* raw = c.get();
  constraints_.push_back(std::move(c));
  world_.addConstraint(raw, true);  // linked parts never collide with each other
  return raw;
}

RigidGripper::RigidGripper(btDiscreteDynamicsWorld& world, const RigidGripperSpec& spec, const GripperModel& g,
                           const Eigen::Isometry3d& T_world_base, const DressPart& dress)
    : world_(world), spec_(spec), T_world_base_(T_world_base) {
  lift_axis_base_ = T_world_base.linear().transpose() * Eigen::Vector3d::UnitZ();
  // The palm: kinematic (infinite mass), moved along the gantry's path. The multibody's gantry
  // is a position servo with a 2000 N limit and gain 0.3 per step: against the at most a few
  // hundred newtons a grip puts on it, it tracks its path to well under a millimetre.
  T_base_palm_ = translation(Eigen::Vector3d(0, 0, -g.palm_offset_m - 0.5 * g.palm_size_m.z()));
  links_[kPalmLink] = add_body(0.0, g.palm_size_m, T_world_base * T_base_palm_, 0.0, kPalmLink, dress);

  const double Lp = g.proximal_length_m, Ld = g.distal_length_m, t = g.finger_thickness_m;
  // Tip force F: torque F (Lp + Ld) at the proximal joint of a straight finger and F Ld at the
  // distal one (x distal_torque_ratio), as the multibody's motors.
  const double dt = spec.time_step_s;
  const double tau_p = g.max_grip_force_n * (Lp + Ld);
  const double tau_d = spec.distal_torque_ratio * g.max_grip_force_n * Ld;
  for (int side = 0; side < 2; ++side) {
    const double s = side == 0 ? 1.0 : -1.0;  // +x on the +y finger closes it towards -y
    const double w = finger_width_m(g, side);
    const Eigen::Vector3d pivot_G = proximal_hinge_G(g, side);
    const int prox = kFirstFingerLink + 2 * side, dist = prox + 1;
    btRigidBody* p = add_body(spec.finger_link_mass_kg, Eigen::Vector3d(w, t, Lp),
                              T_world_base * translation(pivot_G + Eigen::Vector3d(0, 0, 0.5 * Lp)),
                              spec.finger_armature_kgm2, prox, dress);
    btRigidBody* d = add_body(spec.finger_link_mass_kg, Eigen::Vector3d(w, t, Ld),
                              T_world_base * translation(pivot_G + Eigen::Vector3d(0, 0, Lp + 0.5 * Ld)),
                              spec.finger_armature_kgm2, dist, dress);
    const btVector3 axis(btScalar(s), 0, 0);
    Joint jp;
    jp.parent = links_[kPalmLink];
    jp.child = p;
    jp.axis_parent = axis;
    jp.upper = spec.proximal_max_angle_rad;
    jp.close_speed = spec.close_speed_radps;
    jp.max_impulse = tau_p * dt;
    add_joint(jp, pivot_G - T_base_palm_.translation(), Eigen::Vector3d(0, 0, -0.5 * Lp));
    Joint jd;
    jd.parent = p;
    jd.child = d;
    jd.axis_parent = axis;
    jd.upper = spec.distal_max_angle_rad;
    jd.close_speed = spec.distal_speed_ratio * spec.close_speed_radps;
    jd.max_impulse = tau_d * dt;
    add_joint(jd, Eigen::Vector3d(0, 0, 0.5 * Lp), Eigen::Vector3d(0, 0, -0.5 * Ld));
  }
  if (spec.couple_fingers) {
    // q_0 = q_1 for the proximal joints (one actuator for both). The axes are the phalanges'
    // own; their angular velocities are relative to the palm because the palm never rotates.
    coupling_ = keep(std::make_unique<AngularRow>(*joints_[0].child, *joints_[2].child, joints_[0].axis_parent,
                                                  joints_[2].axis_parent, btScalar(-1)));
  }
  hold_open();
  before_step();
}

RigidGripper::~RigidGripper() {
  for (auto& c : constraints_) world_.removeConstraint(c.get());
  for (auto& b : bodies_) world_.removeRigidBody(b.get());
}

btRigidBody* RigidGripper::add_body(double mass_kg, const Eigen::Vector3d& size_m, const Eigen::Isometry3d& T_world_body,
                                    double armature_x_kgm2, int link, const DressPart& dress) {
  auto box = std::make_unique<btBoxShape>(bt(0.5 * size_m));
  box->setMargin(btScalar(spec_.margin_m));
  btVector3 inertia(0, 0, 0);
  if (mass_kg > 0) {
    box->calculateLocalInertia(btScalar(mass_kg), inertia);
    // Reflected actuator inertia about the hinge (x) axis, as the multibody's armature. The
    // same is added about y and z: the palm never rotates and both hinges share the x axis, so
    // a phalanx only ever turns about x and its moments about y and z do not enter the exact
    // motion. They do enter the iterative solve: a 2 cm pad's own moment about its long axis
    // (~3e-6 kg m^2) against a 200 N contact an edge away leaves the hinge rows so
    // ill-conditioned that 30 cold-started iterations let the finger twist by tens of degrees
    // (measured, 2F-85 on a cylinder).
    inertia += btVector3(btScalar(armature_x_kgm2), btScalar(armature_x_kgm2), btScalar(armature_x_kgm2));
  }
  motion_states_.push_back(std::make_unique<btDefaultMotionState>(bt(T_world_body)));
  btRigidBody::btRigidBodyConstructionInfo info(btScalar(mass_kg), motion_states_.back().get(), box.get(), inertia);
  info.m_linearDamping = 0;
  info.m_angularDamping = 0;
  bodies_.push_back(std::make_unique<btRigidBody>(info));
  btRigidBody* body = bodies_.back().get();
  if (mass_kg <= 0) body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
  dress(*body, *box, mass_kg > 0);
  if (mass_kg > 0) {
    body->setRollingFriction(btScalar(kFingerRollingFriction_m));
    body->setAnisotropicFriction(btVector3(0, 0, 0), btCollisionObject::CF_ANISOTROPIC_ROLLING_FRICTION);
  }
  body->setActivationState(DISABLE_DEACTIVATION);
  body->setUserIndex2(link);
  world_.addRigidBody(body, spec_.group, spec_.mask);
  shapes_.push_back(std::move(box));
  links_[link] = body;
  return body;
}

void RigidGripper::add_joint(Joint j, const Eigen::Vector3d& pivot_parent, const Eigen::Vector3d& pivot_child) {
  // Hinge frames: z along the joint axis (+-x of the parent), at the pivot in each body.
  const btQuaternion z_to_axis(btVector3(0, 1, 0), btScalar(j.axis_parent.x() > 0 ? M_PI_2 : -M_PI_2));
  btTransform frame_parent(z_to_axis, bt(pivot_parent)), frame_child(z_to_axis, bt(pivot_child));
  auto* hinge = keep(std::make_unique<btHingeConstraint>(*j.parent, *j.child, frame_parent, frame_child));
  hinge_warm_.push_back(std::make_unique<JointWarmStart>(*hinge));
  // Rows with the child's hinge axis first: w_child . n - w_parent . n = qdot.
  auto row = [&]() {
    return keep(std::make_unique<AngularRow>(*j.child, *j.parent, j.axis_parent, j.axis_parent, btScalar(-1)));
  };
  j.motor = row();
  j.stop_lower = row();
  j.stop_upper = row();
  joints_.push_back(j);
}

void RigidGripper::set_palm_path(double lift_m, double approach_m) {
  lift_m_ = lift_m;
  approach_m_ = approach_m;
  const Eigen::Vector3d d_base = lift_axis_base_ * lift_m + Eigen::Vector3d::UnitZ() * approach_m;
  links_[kPalmLink]->getMotionState()->setWorldTransform(bt(T_world_base_ * translation(d_base) * T_base_palm_));
}

void RigidGripper::place_at_rest(double approach_m) {
  const btVector3 shift = bt(T_world_base_.linear().col(2) * (approach_m - approach_m_));
  set_palm_path(lift_m_, approach_m);
  for (auto& body : bodies_) {
    btTransform T = body->getWorldTransform();
    T.setOrigin(T.getOrigin() + shift);
    if (body->isKinematicObject()) body->getMotionState()->getWorldTransform(T);  // the path's pose
    body->setWorldTransform(T);
    body->setInterpolationWorldTransform(T);  // no velocity from the jump: at rest
    body->getMotionState()->setWorldTransform(T);
    body->setLinearVelocity(btVector3(0, 0, 0));
    body->setAngularVelocity(btVector3(0, 0, 0));
    body->setInterpolationLinearVelocity(btVector3(0, 0, 0));
    body->setInterpolationAngularVelocity(btVector3(0, 0, 0));
  }
}

void RigidGripper::place_moving(double approach_m, double speed_mps) {
  const btVector3 z_G = bt(Eigen::Vector3d(T_world_base_.linear().col(2)));
  // Bullet moves the kinematic palm at the start of a step and integrates the phalanges after
  // its hinge rows (v + erp x error / dt) are solved: their fixed point is one step ahead of the
  // palm's pose (the start-up lag shrinks by 1 - erp a step).
  const btScalar shift_m = btScalar(approach_m - approach_m_);
  const btScalar lead_m = btScalar(speed_mps * spec_.time_step_s);
  set_palm_path(lift_m_, approach_m);
  for (auto& body : bodies_) {
    btTransform T = body->getWorldTransform();
    T.setOrigin(T.getOrigin() + z_G * (body->isKinematicObject() ? shift_m : shift_m + lead_m));
    if (body->isKinematicObject()) body->getMotionState()->getWorldTransform(T);  // the path's pose
    body->setWorldTransform(T);
    body->setInterpolationWorldTransform(T);  // the next path step, not the jump, sets the palm's speed
    body->getMotionState()->setWorldTransform(T);
    const btVector3 v = body->isKinematicObject() ? z_G * btScalar(speed_mps)
                                                  : body->getLinearVelocity() + z_G * btScalar(speed_mps);
    body->setLinearVelocity(v);
    body->setInterpolationLinearVelocity(v);
  }
}

void RigidGripper::hold_open() { closing_ = false; }
void RigidGripper::close() { closing_ = true; }

double RigidGripper::angle(const Joint& j) const {
  const btQuaternion rel = j.parent->getWorldTransform().getRotation().inverse() * j.child->getWorldTransform().getRotation();
  const double along = rel.x() * j.axis_parent.x() + rel.y() * j.axis_parent.y() + rel.z() * j.axis_parent.z();
  return std::remainder(2.0 * std::atan2(along, double(rel.w())), 2.0 * M_PI);
}

void RigidGripper::before_step() {
  const double dt = spec_.time_step_s;
  const btScalar inf = SIMD_INFINITY;
  const btScalar w = btScalar(spec_.joint_warm_start_factor);
  for (auto& h : hinge_warm_) h->before_step(btScalar(dt), w);
  for (const Joint& j : joints_) {
    const double q = angle(j);
    // Force-limited velocity servo (closing) or the multibody's hold-open position servo.
    const double target = closing_ ? j.close_speed : kHoldGain * (0.0 - q) / dt;
    j.motor->set(true, btScalar(target), btScalar(-j.max_impulse), btScalar(j.max_impulse), w);
    // Stops, speculative as the multibody's: a gap may close within the step, a violation
    // is corrected by kErp per step.
    const double gap_lower = q - j.lower, gap_upper = j.upper - q;
    const double reach_lower = gap_lower >= 0 ? gap_lower : kErp * gap_lower;
    const double reach_upper = gap_upper >= 0 ? gap_upper : kErp * gap_upper;
    j.stop_lower->set(true, btScalar(-reach_lower / dt), 0, inf, w);
    j.stop_upper->set(true, btScalar(reach_upper / dt), -inf, 0, w);
  }
  if (coupling_) {
    const double error = angle(joints_[2]) - angle(joints_[0]);
    coupling_->set(true, btScalar(kErp * error / dt), btScalar(-spec_.coupling_max_impulse_nms),
                   btScalar(spec_.coupling_max_impulse_nms), w);
  }
}

double RigidGripper::joint_position(int joint) const {
  if (joint == 0) return lift_m_;
  if (joint == 1) return approach_m_;
  return angle(joints_.at(static_cast<std::size_t>(joint - kFirstFingerLink)));
}

double RigidGripper::close_speed(int joint) const {
  return joints_.at(static_cast<std::size_t>(joint - kFirstFingerLink)).close_speed;
}

const btCollisionObject& RigidGripper::part(int link) const { return *links_.at(static_cast<std::size_t>(link)); }

}  // namespace graspbench::bullet_check
