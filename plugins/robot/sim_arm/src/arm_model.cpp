#include "arm_model.hpp"

#include <graspbench/rng.hpp>
#include <graspbench/config.hpp>
#include <graspbench/error.hpp>
#include <graspbench/plugin.hpp>

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>

namespace graspbench::sim_arm {

namespace {

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  T.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return T;
}

std::optional<Shape> to_shape(const urdf::Collision& collision, const std::string& link,
                              const std::filesystem::path& file) {
  Shape shape;
  shape.T_link_shape = to_isometry(collision.origin);
  const urdf::Geometry* g = collision.geometry.get();
  if (g == nullptr) return std::nullopt;
  switch (g->type) {
    case urdf::Geometry::BOX: {
      const auto* box = static_cast<const urdf::Box*>(g);
      shape.type = Shape::Type::box;
      shape.box_size_m = Eigen::Vector3d(box->dim.x, box->dim.y, box->dim.z);
      return shape;
    }
    case urdf::Geometry::CYLINDER: {
      const auto* cyl = static_cast<const urdf::Cylinder*>(g);
      shape.type = Shape::Type::cylinder;
      shape.radius_m = cyl->radius;
      shape.length_m = cyl->length;
      return shape;
    }
    case urdf::Geometry::SPHERE: {
      shape.type = Shape::Type::sphere;
      shape.radius_m = static_cast<const urdf::Sphere*>(g)->radius;
      return shape;
    }
    default:
      // Meshes are for viewing only: sim_arm checks primitives (docs/planning.md).
      throw Error(file.string() + ": link '" + link +
                  "' has a mesh collision geometry; sim_arm needs boxes, cylinders or spheres");
  }
}

Eigen::Isometry3d joint_motion(const Joint& joint, double q) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (joint.type == Joint::Type::revolute) {
    T.linear() = Eigen::AngleAxisd(q, joint.axis).toRotationMatrix();
  } else if (joint.type == Joint::Type::prismatic) {
    T.translation() = q * joint.axis;
  }
  return T;
}

}  // namespace

Eigen::Isometry3d dh_transform(double theta, double d, double a, double alpha) {
  const double ct = std::cos(theta), st = std::sin(theta), ca = std::cos(alpha), sa = std::sin(alpha);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.matrix() << ct, -st * ca, st * sa, a * ct,  //
      st, ct * ca, -ct * sa, a * st,            //
      0, sa, ca, d,                             //
      0, 0, 0, 1;
  return T;
}

Eigen::Isometry3d ur_dh_forward(const UrDh& dh, const JointVector& q) {
  const double d[6] = {dh.d1, 0, 0, dh.d4, dh.d5, dh.d6};
  const double a[6] = {0, dh.a2, dh.a3, 0, 0, 0};
  const double alpha[6] = {M_PI / 2, 0, 0, M_PI / 2, -M_PI / 2, 0};
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 6; ++i) T = T * dh_transform(q[i], d[i], a[i], alpha[i]);
  return T;
}

int ArmModel::link_index(const std::string& name) const {
  for (std::size_t i = 0; i < links_.size(); ++i)
    if (links_[i].name == name) return static_cast<int>(i);
  return -1;
}

ArmModel ArmModel::load(const std::filesystem::path& urdf_file,
                        const std::optional<std::filesystem::path>& sidecar_file,
                        const ArmModelOptions& options) {
  if (!std::filesystem::exists(urdf_file)) throw Error("URDF file not found: " + urdf_file.string());
  urdf::ModelInterfaceSharedPtr urdf_model = urdf::parseURDFFile(urdf_file.string());
  if (!urdf_model) throw Error(urdf_file.string() + ": not a valid URDF (urdfdom could not parse it)");

  ArmModel model;
  model.source_ = urdf_file.string();
  std::string base_name = urdf_model->getRoot()->name;
  std::string tip_name = urdf_model->getLink("tool0") ? "tool0" : "";
  std::optional<std::vector<double>> home;

  std::optional<ConfigMap> sidecar;
  if (sidecar_file && std::filesystem::exists(*sidecar_file)) {
    sidecar.emplace(load_yaml_file(*sidecar_file), *sidecar_file);
    base_name = sidecar->get_string("base_link", base_name);
    tip_name = sidecar->get_string("tip_link", tip_name);
  }

  // Links and joints below base_link, breadth first (so joints are in topological order).
  std::map<std::string, int> link_of;
  std::deque<urdf::LinkConstSharedPtr> queue;
  urdf::LinkConstSharedPtr base = urdf_model->getLink(base_name);
  if (!base) throw Error(urdf_file.string() + ": no link named '" + base_name + "'");
  queue.push_back(base);
  model.links_.push_back(Link{base->name, -1, {}});
  link_of[base->name] = 0;
  while (!queue.empty()) {
    urdf::LinkConstSharedPtr link = queue.front();
    queue.pop_front();
    const int link_idx = link_of.at(link->name);
    for (const auto& collision : link->collision_array) {
      if (!collision) continue;
      if (auto shape = to_shape(*collision, link->name, urdf_file)) model.links_[link_idx].shapes.push_back(*shape);
    }
    for (const auto& child_joint : link->child_joints) {
      Joint joint;
      joint.name = child_joint->name;
      joint.parent_link = link_idx;
      joint.T_parent_joint = to_isometry(child_joint->parent_to_joint_origin_transform);
      joint.axis = Eigen::Vector3d(child_joint->axis.x, child_joint->axis.y, child_joint->axis.z);
      if (joint.axis.norm() > 0) joint.axis.normalize();
      switch (child_joint->type) {
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS: joint.type = Joint::Type::revolute; break;
        case urdf::Joint::PRISMATIC: joint.type = Joint::Type::prismatic; break;
        case urdf::Joint::FIXED: joint.type = Joint::Type::fixed; break;
        default:
          throw Error(urdf_file.string() + ": joint '" + joint.name + "' is of a type sim_arm does not model");
      }
      if (joint.type != Joint::Type::fixed) {
        double lower = -M_PI, upper = M_PI, velocity = M_PI;
        if (child_joint->limits) {
          if (child_joint->type != urdf::Joint::CONTINUOUS) {
            lower = child_joint->limits->lower;
            upper = child_joint->limits->upper;
          } else {
            lower = -2 * M_PI;
            upper = 2 * M_PI;
          }
          if (child_joint->limits->velocity > 0) velocity = child_joint->limits->velocity;
        }
        if (joint.type == Joint::Type::revolute) {
          lower = std::max(lower, -options.planning_joint_limit_rad);
          upper = std::min(upper, options.planning_joint_limit_rad);
        }
        joint.limit = JointLimit{lower, upper, velocity};
      }
      urdf::LinkConstSharedPtr child = urdf_model->getLink(child_joint->child_link_name);
      joint.child_link = static_cast<int>(model.links_.size());
      model.joints_.push_back(joint);
      model.links_.push_back(Link{child->name, static_cast<int>(model.joints_.size()) - 1, {}});
      link_of[child->name] = joint.child_link;
      queue.push_back(child);
    }
  }

  if (tip_name.empty()) {
    // No tool0 and no sidecar: follow the first child down to a leaf.
    int link = 0;
    for (bool moved = true; moved;) {
      moved = false;
      for (std::size_t j = 0; j < model.joints_.size(); ++j)
        if (model.joints_[j].parent_link == link) {
          link = model.joints_[j].child_link;
          moved = true;
          break;
        }
    }
    tip_name = model.links_[link].name;
  }
  model.tip_link_ = model.link_index(tip_name);
  if (model.tip_link_ < 0)
    throw Error(urdf_file.string() + ": tip link '" + tip_name + "' is not below '" + base_name + "'");

  // The chain base -> tip; its moving joints are the configuration. Off-chain joints stay at 0.
  for (int link = model.tip_link_; model.links_[link].parent_joint >= 0;) {
    const int j = model.links_[link].parent_joint;
    model.chain_.push_back(j);
    link = model.joints_[j].parent_link;
  }
  std::reverse(model.chain_.begin(), model.chain_.end());
  for (int j : model.chain_)
    if (model.joints_[j].type != Joint::Type::fixed) {
      model.joints_[j].q_index = static_cast<int>(model.actuated_.size());
      model.actuated_.push_back(j);
    }
  if (model.actuated_.empty()) throw Error(urdf_file.string() + ": no moving joint between base and tip");
  model.home_ = JointVector::Zero(model.dof());

  if (sidecar) {
    if (sidecar->has("home")) {
      const auto values = sidecar->get_reals("home", static_cast<std::size_t>(model.dof()));
      for (int i = 0; i < model.dof(); ++i) model.home_[i] = values[i];
      if (!model.within_limits(model.home_))
        throw sidecar->error("home", "home configuration is outside the planning joint limits");
    }
    if (sidecar->has("ik")) {
      ConfigMap ik = sidecar->get_map("ik");
      const std::string solver = ik.get_string("solver", "numeric");
      if (solver != "numeric" && solver != "ur_analytic")
        throw ik.error("solver", "expected 'numeric' or 'ur_analytic'");
      if (solver == "ur_analytic") {
        ConfigMap dh = ik.get_map("dh");
        UrDh p;
        p.d1 = dh.get_real("d1");
        p.a2 = dh.get_real("a2");
        p.a3 = dh.get_real("a3");
        p.d4 = dh.get_real("d4");
        p.d5 = dh.get_real("d5");
        p.d6 = dh.get_real("d6");
        dh.finish();
        if (model.dof() != 6) throw ik.error("solver", "ur_analytic needs a 6-joint chain");
        // The closed form is only valid when the URDF realises exactly this DH model.
        Rng rng(7);
        for (int trial = 0; trial < 20; ++trial) {
          JointVector q(6);
          for (int i = 0; i < 6; ++i) q[i] = uniform_real(rng, -M_PI, M_PI);
          const Eigen::Isometry3d T_urdf = model.tip_pose(q), T_dh = ur_dh_forward(p, q);
          if ((T_urdf.matrix() - T_dh.matrix()).cwiseAbs().maxCoeff() > 1e-6)
            throw ik.error("dh", "the URDF's forward kinematics does not match this DH table (" +
                                     urdf_file.string() + ")");
        }
        model.ur_dh_ = p;
      }
      ik.finish();
    }
    if (sidecar->has("world_collision_ignore")) {
      for (const auto& item : sidecar->get_sequence("world_collision_ignore")) {
        const std::string name = item.as<std::string>();
        if (model.link_index(name) < 0) throw sidecar->error("world_collision_ignore", "unknown link '" + name + "'");
        model.world_ignore_.push_back(name);
      }
    }
    if (sidecar->has("disabled_collision_pairs")) {
      for (const auto& pair : sidecar->get_sequence("disabled_collision_pairs")) {
        if (!pair.IsSequence() || pair.size() != 2)
          throw sidecar->error("disabled_collision_pairs", "each entry must be [link_a, link_b]");
        const std::string a = pair[0].as<std::string>(), b = pair[1].as<std::string>();
        for (const auto& n : {a, b})
          if (n != "gripper" && model.link_index(n) < 0)
            throw sidecar->error("disabled_collision_pairs", "unknown link '" + n + "'");
        model.disabled_pairs_.emplace_back(a, b);
      }
    }
    sidecar->finish();
  }
  return model;
}

void ArmModel::link_poses(const JointVector& q, std::vector<Eigen::Isometry3d>& T_base_link) const {
  T_base_link[0].setIdentity();
  for (const Joint& joint : joints_) {
    const double qj = joint.q_index >= 0 ? q[joint.q_index] : 0.0;
    T_base_link[joint.child_link] = T_base_link[joint.parent_link] * joint.T_parent_joint * joint_motion(joint, qj);
  }
}

Eigen::Isometry3d ArmModel::tip_pose(const JointVector& q) const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int j : chain_) {
    const Joint& joint = joints_[j];
    T = T * joint.T_parent_joint * joint_motion(joint, joint.q_index >= 0 ? q[joint.q_index] : 0.0);
  }
  return T;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> ArmModel::tip_jacobian(const JointVector& q) const {
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, dof());
  std::vector<Eigen::Isometry3d> T_joint(chain_.size());
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (std::size_t k = 0; k < chain_.size(); ++k) {
    const Joint& joint = joints_[chain_[k]];
    T = T * joint.T_parent_joint;
    T_joint[k] = T;  // joint frame before its own motion: the axis is expressed here
    T = T * joint_motion(joint, joint.q_index >= 0 ? q[joint.q_index] : 0.0);
  }
  const Eigen::Vector3d p_tip = T.translation();
  for (std::size_t k = 0; k < chain_.size(); ++k) {
    const Joint& joint = joints_[chain_[k]];
    if (joint.q_index < 0) continue;
    const Eigen::Vector3d axis = T_joint[k].linear() * joint.axis;
    if (joint.type == Joint::Type::revolute) {
      J.col(joint.q_index) << axis.cross(p_tip - T_joint[k].translation()), axis;
    } else {
      J.col(joint.q_index) << axis, Eigen::Vector3d::Zero();
    }
  }
  return J;
}

bool ArmModel::within_limits(const JointVector& q, double tolerance) const {
  if (q.size() != dof()) return false;
  for (int i = 0; i < dof(); ++i) {
    const JointLimit& l = joints_[actuated_[i]].limit;
    if (!(q[i] >= l.lower - tolerance && q[i] <= l.upper + tolerance)) return false;
  }
  return true;
}

}  // namespace graspbench::sim_arm
