#include "sim_arm.hpp"

#include "ur_ik.hpp"

#include <graspbench/rng.hpp>
#include <graspbench/error.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

namespace graspbench::sim_arm {

using fcl::AABBd;
using fcl::CollisionGeometryd;
using fcl::CollisionObjectd;

struct SimArm::Workspace {
  std::vector<Eigen::Isometry3d> T_base_link;
  std::vector<Eigen::Isometry3d> T_world_body;  // one per body
  std::vector<std::unique_ptr<CollisionObjectd>> objects;  // one per body
  std::vector<char> fcl_placed;  // spheres_fcl: objects[i] already at T_world_body[i]
};

namespace {

std::shared_ptr<CollisionGeometryd> make_geometry(const Shape& shape) {
  switch (shape.type) {
    case Shape::Type::box: return std::make_shared<fcl::Boxd>(shape.box_size_m);
    case Shape::Type::cylinder: return std::make_shared<fcl::Cylinderd>(shape.radius_m, shape.length_m);
    case Shape::Type::sphere: return std::make_shared<fcl::Sphered>(shape.radius_m);
  }
  return nullptr;
}

std::shared_ptr<CollisionGeometryd> make_mesh(const Mesh& mesh) {
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Vector3d> vertices(mesh.vertices_m.begin(), mesh.vertices_m.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
  model->beginModel();
  model->addSubModel(vertices, triangles);
  model->endModel();
  return model;
}

struct StopAtFirst {
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  bool done = false;
};

bool stop_at_first(CollisionObjectd* a, CollisionObjectd* b, void* data) {
  auto* d = static_cast<StopAtFirst*>(data);
  if (d->done) return true;
  fcl::collide(a, b, d->request, d->result);
  if (d->result.isCollision()) d->done = true;
  return d->done;
}

fcl::CollisionRequestd make_request() {
  fcl::CollisionRequestd request;
  request.num_max_contacts = 1;
  request.enable_contact = false;
  request.gjk_solver_type = fcl::GST_LIBCCD;  // ~4x faster than GST_INDEP here (notes/planning.md)
  return request;
}

double point_box_distance(const Eigen::Vector3d& p_world, const Eigen::Isometry3d& T_box_world,
                          const Eigen::Vector3d& half) {
  const Eigen::Vector3d p = T_box_world * p_world;
  return (p.cwiseAbs() - half).cwiseMax(0.0).norm();
}

/// Separating-axis test of two oriented boxes (Gottschalk et al. 1996): true when they overlap.
bool obb_overlap(const Eigen::Isometry3d& Ta, const Eigen::Vector3d& ea, const Eigen::Isometry3d& Tb,
                 const Eigen::Vector3d& eb) {
  const Eigen::Matrix3d R = Ta.linear().transpose() * Tb.linear();
  const Eigen::Vector3d t = Ta.linear().transpose() * (Tb.translation() - Ta.translation());
  const Eigen::Matrix3d A = R.cwiseAbs().array() + 1e-9;
  for (int i = 0; i < 3; ++i)
    if (std::abs(t[i]) > ea[i] + eb.dot(A.row(i))) return false;
  for (int j = 0; j < 3; ++j)
    if (std::abs(t.dot(R.col(j))) > ea.dot(A.col(j)) + eb[j]) return false;
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double ra = ea[i1] * A(i2, j) + ea[i2] * A(i1, j);
      const double rb = eb[j1] * A(i, j2) + eb[j2] * A(i, j1);
      if (std::abs(t[i2] * R(i1, j) - t[i1] * R(i2, j)) > ra + rb) return false;
    }
  }
  return true;
}

Eigen::Vector3d obb_half_of(const Shape& shape) {
  switch (shape.type) {
    case Shape::Type::box: return shape.box_size_m / 2;
    case Shape::Type::cylinder: return Eigen::Vector3d(shape.radius_m, shape.radius_m, shape.length_m / 2);
    case Shape::Type::sphere: return Eigen::Vector3d::Constant(shape.radius_m);
  }
  return Eigen::Vector3d::Zero();
}

int rigid_root(const ArmModel& model, int link) {
  while (model.links()[link].parent_joint >= 0 &&
         model.joints()[model.links()[link].parent_joint].type == Joint::Type::fixed)
    link = model.joints()[model.links()[link].parent_joint].parent_link;
  return link;
}

int parent_link(const ArmModel& model, int link) {
  const int j = model.links()[link].parent_joint;
  return j < 0 ? -1 : model.joints()[j].parent_link;
}

}  // namespace

SphereCover cover_with_spheres(const Shape& shape) {
  SphereCover c;
  auto add = [&](const Eigen::Vector3d& centre, double r) {
    c.centres.push_back(shape.T_link_shape * centre);
    c.radii.push_back(r);
  };
  if (shape.type == Shape::Type::sphere) {
    add(Eigen::Vector3d::Zero(), shape.radius_m);
  } else if (shape.type == Shape::Type::cylinder) {
    // Spheres on the axis at spacing s = L/n <= r: a point at radial distance <= r and axial
    // offset <= s/2 from a centre is within sqrt(r^2 + (s/2)^2) of it.
    const double r = shape.radius_m, L = shape.length_m;
    const int n = std::max(1, static_cast<int>(std::ceil(L / r)));
    const double step = L / n, radius = std::sqrt(r * r + 0.25 * step * step);
    for (int i = 0; i < n; ++i) add(Eigen::Vector3d(0, 0, -L / 2 + step * (i + 0.5)), radius);
  } else {
    // Cells of edge about the smallest box edge; each cell inside its circumscribed sphere.
    const Eigen::Vector3d size = shape.box_size_m;
    const double edge = std::max(size.minCoeff(), 1e-4);
    Eigen::Vector3i n;
    for (int k = 0; k < 3; ++k) n[k] = std::max(1, static_cast<int>(std::ceil(size[k] / edge - 1e-9)));
    const Eigen::Vector3d cell = size.cwiseQuotient(n.cast<double>());
    const double radius = 0.5 * cell.norm();
    for (int i = 0; i < n.x(); ++i)
      for (int j = 0; j < n.y(); ++j)
        for (int k = 0; k < n.z(); ++k)
          add(Eigen::Vector3d(-size.x() / 2 + cell.x() * (i + 0.5), -size.y() / 2 + cell.y() * (j + 0.5),
                              -size.z() / 2 + cell.z() * (k + 0.5)),
              radius);
  }
  // Bounding sphere: centroid of the centres, radius reaching every sphere.
  for (const auto& x : c.centres) c.bound_centre += x;
  c.bound_centre /= static_cast<double>(c.centres.size());
  for (std::size_t i = 0; i < c.centres.size(); ++i)
    c.bound_radius = std::max(c.bound_radius, (c.centres[i] - c.bound_centre).norm() + c.radii[i]);
  return c;
}

SimArm::SimArm(const SimArmConfig& config)
    : config_(config),
      model_(ArmModel::load(config.urdf_file, config.sidecar,
                            ArmModelOptions{config.planning_joint_limit_rad})) {
  throw_unless(config.collision_model == "fcl" || config.collision_model == "spheres" ||
                   config.collision_model == "spheres_fcl",
               "sim_arm: collision_model must be fcl, spheres or spheres_fcl, got '" + config.collision_model + "'");
  rebuild_bodies();
  set_scene(Scene{});
}

SimArm::~SimArm() = default;

std::vector<std::string> SimArm::joint_names() const {
  std::vector<std::string> names;
  for (int j : model_.actuated_joints()) names.push_back(model_.joints()[j].name);
  return names;
}

std::vector<JointLimit> SimArm::joint_limits() const {
  std::vector<JointLimit> limits;
  for (int j : model_.actuated_joints()) limits.push_back(model_.joints()[j].limit);
  return limits;
}

void SimArm::rebuild_bodies() {
  bodies_.clear();
  const std::set<std::string> world_ignore(model_.world_ignore_links().begin(), model_.world_ignore_links().end());
  for (std::size_t l = 0; l < model_.links().size(); ++l) {
    const Link& link = model_.links()[l];
    for (const Shape& shape : link.shapes) {
      Shape centred = shape;
      centred.T_link_shape.setIdentity();  // the cover is in the body's own frame
      bodies_.push_back(Body{link.name, static_cast<int>(l), make_geometry(shape), shape.T_link_shape,
                             world_ignore.count(link.name) == 0, cover_with_spheres(centred), obb_half_of(shape)});
    }
  }
  if (gripper_) {
    // The gripper as boxes in its grasp frame G (types.hpp): the palm behind the grasp centre and
    // two open fingers at ±y_G, reaching forward along +z_G from the palm face.
    const GripperModel& g = *gripper_;
    const Eigen::Isometry3d T_tip_grasp = g.T_flange_grasp;
    auto add_box = [&](const Eigen::Vector3d& size, const Eigen::Vector3d& centre_grasp) {
      if (size.minCoeff() <= 0) return;
      Eigen::Isometry3d T_grasp_box = Eigen::Isometry3d::Identity();
      T_grasp_box.translation() = centre_grasp;
      Shape box;
      box.type = Shape::Type::box;
      box.box_size_m = size;
      bodies_.push_back(Body{"gripper", model_.tip_link(), std::make_shared<fcl::Boxd>(size),
                             T_tip_grasp * T_grasp_box, true, cover_with_spheres(box), size / 2});
    };
    add_box(g.palm_size_m, Eigen::Vector3d(0, 0, -(g.palm_offset_m + g.palm_size_m.z() / 2)));
    const bool parallel = g.type == GripperType::parallel_jaw;
    const double half_open = g.max_opening_m / 2;  // an under-actuated hand's one open pose
    const double length = parallel ? g.finger_depth_m : g.proximal_length_m + g.distal_length_m;
    const double thickness = g.finger_thickness_m;
    const double width = (!parallel && g.width_m > 0) ? g.width_m : g.palm_size_m.x();
    for (double side : {1.0, -1.0})
      add_box(Eigen::Vector3d(width, thickness, length),
              Eigen::Vector3d(0, side * (half_open + thickness / 2), -g.palm_offset_m + length / 2));
  }

  // Self-collision pairs: every pair of groups except neighbours (parent/child across one moving
  // joint, or rigidly attached) and the sidecar's disabled pairs.
  std::set<std::pair<std::string, std::string>> disabled;
  for (const auto& [a, b] : model_.disabled_pairs()) {
    disabled.emplace(a, b);
    disabled.emplace(b, a);
  }
  auto neighbours = [&](int la, int lb) {
    const int ra = rigid_root(model_, la), rb = rigid_root(model_, lb);
    if (ra == rb) return true;
    const int pa = parent_link(model_, ra), pb = parent_link(model_, rb);
    return (pa >= 0 && rigid_root(model_, pa) == rb) || (pb >= 0 && rigid_root(model_, pb) == ra);
  };
  self_pairs_.clear();
  for (std::size_t i = 0; i < bodies_.size(); ++i)
    for (std::size_t j = i + 1; j < bodies_.size(); ++j) {
      const Body &a = bodies_[i], &b = bodies_[j];
      if (a.group == b.group || disabled.count({a.group, b.group})) continue;
      if (a.group != "gripper" && b.group != "gripper" && neighbours(a.link, b.link)) continue;
      if ((a.group == "gripper" || b.group == "gripper") && neighbours(a.link, b.link) &&
          rigid_root(model_, a.link) == rigid_root(model_, b.link))
        continue;  // the gripper is rigidly attached to the tip's link
      self_pairs_.emplace_back(static_cast<int>(i), static_cast<int>(j));
    }
  std::lock_guard<std::mutex> lock(pool_mutex_);
  pool_.clear();  // workspaces hold one object per body
}

void SimArm::mount_gripper(const GripperModel& gripper) {
  gripper_ = gripper;
  rebuild_bodies();
}

void SimArm::set_scene(const Scene& scene) {
  T_world_base_ = scene.T_world_robot_base;
  world_geometry_.clear();
  world_objects_.clear();
  world_boxes_.clear();
  auto add_box = [&](const Eigen::Isometry3d& T_world_box, const Eigen::Vector3d& size) {
    world_boxes_.push_back(WorldBox{T_world_box.inverse(), T_world_box, size / 2});
  };
  auto add_mesh_box = [&](const Mesh& mesh, const Eigen::Isometry3d& T_world_mesh) {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
    for (const auto& v : mesh.vertices_m) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    Eigen::Isometry3d T = T_world_mesh;
    T.translate((lo + hi) / 2);
    add_box(T, hi - lo);
  };
  world_manager_ = std::make_unique<fcl::DynamicAABBTreeCollisionManagerd>();
  auto add = [&](std::shared_ptr<CollisionGeometryd> geometry, const Eigen::Isometry3d& T_world) {
    auto object = std::make_unique<CollisionObjectd>(geometry, T_world);
    object->computeAABB();
    world_geometry_.push_back(geometry);
    world_objects_.push_back(std::move(object));
  };
  if (scene.table) {
    const Table& t = *scene.table;
    Eigen::Isometry3d T_world_box = t.T_world_top;
    T_world_box.translate(Eigen::Vector3d(0, 0, -t.thickness_m / 2));
    add(std::make_shared<fcl::Boxd>(t.size_m.x(), t.size_m.y(), t.thickness_m), T_world_box);
    add_box(T_world_box, Eigen::Vector3d(t.size_m.x(), t.size_m.y(), t.thickness_m));
  }
  for (const SceneObject& object : scene.objects)
    if (!object.model.mesh_object.triangles.empty()) {
      add(make_mesh(object.model.mesh_object), object.T_world_object);
      add_mesh_box(object.model.mesh_object, object.T_world_object);
    }
  for (const Obstacle& obstacle : scene.obstacles) {
    if (obstacle.mesh && !obstacle.mesh->triangles.empty()) {
      add(make_mesh(*obstacle.mesh), obstacle.T_world_obstacle);
      add_mesh_box(*obstacle.mesh, obstacle.T_world_obstacle);
    } else if (obstacle.box_size_m.minCoeff() > 0) {
      add(std::make_shared<fcl::Boxd>(obstacle.box_size_m), obstacle.T_world_obstacle);
      add_box(obstacle.T_world_obstacle, obstacle.box_size_m);
    }
  }
  throw_unless(world_boxes_.size() == world_objects_.size(), "sim_arm: one enclosing box per world object");
  world_empty_ = world_objects_.empty();
  world_aabb_ = AABBd();
  for (auto& object : world_objects_) world_manager_->registerObject(object.get());
  if (!world_empty_) {
    world_aabb_ = world_objects_.front()->getAABB();
    for (auto& object : world_objects_) world_aabb_ += object->getAABB();
  }
  world_manager_->setup();
}

std::unique_ptr<SimArm::Workspace> SimArm::acquire() const {
  {
    std::lock_guard<std::mutex> lock(pool_mutex_);
    if (!pool_.empty()) {
      auto ws = std::move(pool_.back());
      pool_.pop_back();
      return ws;
    }
  }
  auto ws = std::make_unique<Workspace>();
  ws->T_base_link.assign(model_.links().size(), Eigen::Isometry3d::Identity());
  ws->T_world_body.assign(bodies_.size(), Eigen::Isometry3d::Identity());
  for (const Body& body : bodies_) ws->objects.push_back(std::make_unique<CollisionObjectd>(body.geometry));
  return ws;
}

void SimArm::release(std::unique_ptr<Workspace> ws) const {
  std::lock_guard<std::mutex> lock(pool_mutex_);
  if (ws->objects.size() == bodies_.size()) pool_.push_back(std::move(ws));
}

void SimArm::place_poses(const JointVector& q, Workspace& ws) const {
  model_.link_poses(q, ws.T_base_link);
  for (std::size_t i = 0; i < bodies_.size(); ++i)
    ws.T_world_body[i] = T_world_base_ * ws.T_base_link[bodies_[i].link] * bodies_[i].T_link_body;
}

void SimArm::place_bodies(const JointVector& q, Workspace& ws) const {
  place_poses(q, ws);
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    ws.objects[i]->setTransform(ws.T_world_body[i]);
    ws.objects[i]->computeAABB();
  }
}

bool SimArm::spheres_collide(const Workspace& ws) const {
  // World: bounding sphere against each box, then the body's enclosing box against it (flat
  // caps stay tight above the table, where spheres would bulge into it).
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const Body& body = bodies_[i];
    if (!body.check_world) continue;
    const Eigen::Isometry3d& T = ws.T_world_body[i];
    const Eigen::Vector3d bound = T * body.spheres.bound_centre;
    for (const WorldBox& box : world_boxes_) {
      if (point_box_distance(bound, box.T_box_world, box.half_m) > body.spheres.bound_radius) continue;
      if (obb_overlap(T, body.obb_half_m, box.T_world_box, box.half_m)) return true;
    }
  }
  // Self: bounding spheres, then enclosing boxes, then the sphere covers (a pair is reported only
  // when both conservative tests say contact).
  for (const auto& [i, j] : self_pairs_) {
    const SphereCover &a = bodies_[i].spheres, &b = bodies_[j].spheres;
    const Eigen::Isometry3d &Ta = ws.T_world_body[i], &Tb = ws.T_world_body[j];
    if ((Ta * a.bound_centre - Tb * b.bound_centre).norm() > a.bound_radius + b.bound_radius) continue;
    if (!obb_overlap(Ta, bodies_[i].obb_half_m, Tb, bodies_[j].obb_half_m)) continue;
    for (std::size_t s = 0; s < a.centres.size(); ++s) {
      const Eigen::Vector3d ca = Ta * a.centres[s];
      for (std::size_t t = 0; t < b.centres.size(); ++t)
        if ((ca - Tb * b.centres[t]).norm() <= a.radii[s] + b.radii[t]) return true;
    }
  }
  return false;
}

bool SimArm::spheres_fcl_collide(Workspace& ws) const {
  // The conservative tests of spheres_collide, each contact confirmed by FCL for that pair only
  // (robot body and world object, or two robot bodies): the covers contain the bodies, so a body or pair they clear
  // cannot collide in FCL, and every one they cannot clear gets FCL's answer -- the same answers as
  // check(), without re-running FCL on the bodies and pairs already cleared.
  std::vector<char>& placed = ws.fcl_placed;
  placed.assign(bodies_.size(), 0);
  const fcl::CollisionRequestd request = make_request();
  auto place = [&](std::size_t i) {
    if (placed[i]) return;
    ws.objects[i]->setTransform(ws.T_world_body[i]);
    ws.objects[i]->computeAABB();
    placed[i] = 1;
  };
  if (!world_empty_) {
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
      const Body& body = bodies_[i];
      if (!body.check_world) continue;
      const Eigen::Isometry3d& T = ws.T_world_body[i];
      const Eigen::Vector3d bound = T * body.spheres.bound_centre;
      for (std::size_t k = 0; k < world_boxes_.size(); ++k) {
        const WorldBox& box = world_boxes_[k];
        if (point_box_distance(bound, box.T_box_world, box.half_m) > body.spheres.bound_radius) continue;
        if (!obb_overlap(T, body.obb_half_m, box.T_world_box, box.half_m)) continue;
        // world_boxes_[k] encloses world_objects_[k] (set_scene adds them together): FCL on that pair,
        // in the broad phase's argument order (world object first) -- libccd's answer within its
        // tolerance of contact depends on the order, and this keeps it bit-identical to check().
        place(i);
        if (!ws.objects[i]->getAABB().overlap(world_objects_[k]->getAABB())) continue;
        fcl::CollisionResultd result;
        fcl::collide(world_objects_[k].get(), ws.objects[i].get(), request, result);
        if (result.isCollision()) return true;
      }
    }
  }
  for (const auto& [i, j] : self_pairs_) {
    const SphereCover &a = bodies_[i].spheres, &b = bodies_[j].spheres;
    const Eigen::Isometry3d &Ta = ws.T_world_body[i], &Tb = ws.T_world_body[j];
    if ((Ta * a.bound_centre - Tb * b.bound_centre).norm() > a.bound_radius + b.bound_radius) continue;
    if (!obb_overlap(Ta, bodies_[i].obb_half_m, Tb, bodies_[j].obb_half_m)) continue;
    bool maybe = false;
    for (std::size_t s = 0; s < a.centres.size() && !maybe; ++s) {
      const Eigen::Vector3d ca = Ta * a.centres[s];
      for (std::size_t t = 0; t < b.centres.size(); ++t)
        if ((ca - Tb * b.centres[t]).norm() <= a.radii[s] + b.radii[t]) {
          maybe = true;
          break;
        }
    }
    if (!maybe) continue;
    place(i);
    place(j);
    if (!ws.objects[i]->getAABB().overlap(ws.objects[j]->getAABB())) continue;
    fcl::CollisionResultd result;
    fcl::collide(ws.objects[i].get(), ws.objects[j].get(), request, result);
    if (result.isCollision()) return true;
  }
  return false;
}

bool SimArm::check(const JointVector& q, Workspace& ws,
                   std::vector<std::pair<std::string, std::string>>* all_contacts) const {
  place_bodies(q, ws);
  bool hit = false;
  // Scene: broad phase (the world's AABB tree), each robot body culled by the world's AABB first.
  if (!world_empty_) {
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
      if (!bodies_[i].check_world || !ws.objects[i]->getAABB().overlap(world_aabb_)) continue;
      StopAtFirst data;
      data.request = make_request();
      world_manager_->collide(ws.objects[i].get(), &data, stop_at_first);
      if (data.done) {
        if (!all_contacts) return true;
        hit = true;
        all_contacts->emplace_back(bodies_[i].group, "world");
      }
    }
  }
  // Self: non-neighbour pairs, AABB-culled (fcl::collide does no AABB pre-test itself).
  const fcl::CollisionRequestd request = make_request();
  for (const auto& [i, j] : self_pairs_) {
    if (!ws.objects[i]->getAABB().overlap(ws.objects[j]->getAABB())) continue;
    fcl::CollisionResultd result;
    fcl::collide(ws.objects[i].get(), ws.objects[j].get(), request, result);
    if (result.isCollision()) {
      if (!all_contacts) return true;
      hit = true;
      all_contacts->emplace_back(bodies_[i].group, bodies_[j].group);
    }
  }
  return hit;
}

bool SimArm::in_collision(const JointVector& q) const {
  throw_unless(q.size() == dof(), "sim_arm: in_collision got " + std::to_string(q.size()) +
                                      " joint values for a " + std::to_string(dof()) + "-joint arm");
  auto ws = acquire();
  bool hit = false;
  if (config_.collision_model == "fcl") {
    hit = check(q, *ws, nullptr);
  } else if (config_.collision_model == "spheres") {
    place_poses(q, *ws);
    hit = spheres_collide(*ws);
  } else {
    place_poses(q, *ws);
    hit = spheres_fcl_collide(*ws);
  }
  release(std::move(ws));
  return hit;
}

std::vector<std::pair<std::string, std::string>> SimArm::contacts(const JointVector& q) const {
  std::vector<std::pair<std::string, std::string>> out;
  auto ws = acquire();
  check(q, *ws, &out);
  release(std::move(ws));
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

Eigen::Isometry3d SimArm::flange_pose(const JointVector& q) const {
  return T_world_base_ * model_.tip_pose(q);
}

Eigen::Isometry3d SimArm::forward_kinematics(const JointVector& q) const {
  throw_unless(q.size() == dof(), "sim_arm: forward_kinematics got " + std::to_string(q.size()) +
                                      " joint values for a " + std::to_string(dof()) + "-joint arm");
  const Eigen::Isometry3d T_world_flange = flange_pose(q);
  return gripper_ ? T_world_flange * gripper_->T_flange_grasp : T_world_flange;
}

namespace {
double pose_error(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  const double dp = (a.translation() - b.translation()).norm();
  const double dr = Eigen::AngleAxisd(a.linear() * b.linear().transpose()).angle();
  return std::max(dp, dr);
}
}  // namespace

std::vector<JointVector> SimArm::inverse_kinematics(const Eigen::Isometry3d& T_world_grasp,
                                                    const JointVector& seed_in) const {
  const JointVector seed = seed_in.size() == dof() ? seed_in : model_.home();
  const Eigen::Isometry3d T_base_tip =
      T_world_base_.inverse() * T_world_grasp * (gripper_ ? gripper_->T_flange_grasp.inverse() : Eigen::Isometry3d::Identity());
  std::vector<JointVector> candidates;
  if (model_.ur_dh()) {
    // Closed form, then every 2π-shifted copy of each joint that fits the limits.
    for (const JointVector& base : ur_analytic_ik(*model_.ur_dh(), T_base_tip, seed[5])) {
      std::vector<std::vector<double>> options(6);
      for (int i = 0; i < 6; ++i) {
        const JointLimit& l = model_.joints()[model_.actuated_joints()[i]].limit;
        for (int k = -2; k <= 2; ++k) {
          const double v = base[i] + 2 * M_PI * k;
          if (v >= l.lower - 1e-9 && v <= l.upper + 1e-9) options[i].push_back(std::clamp(v, l.lower, l.upper));
        }
      }
      std::vector<JointVector> partial{JointVector(0)};
      for (int i = 0; i < 6; ++i) {
        std::vector<JointVector> next;
        for (const auto& p : partial)
          for (double v : options[i]) {
            JointVector q(i + 1);
            q.head(i) = p;
            q[i] = v;
            next.push_back(q);
          }
        partial.swap(next);
      }
      for (auto& q : partial) candidates.push_back(q);
    }
  } else {
    candidates = numeric_ik(T_base_tip, seed);
  }
  // Verify every candidate with the URDF's own FK and the limits; drop duplicates.
  std::vector<JointVector> solutions;
  for (const JointVector& q : candidates) {
    if (!model_.within_limits(q) || pose_error(model_.tip_pose(q), T_base_tip) > 1e-6) continue;
    bool duplicate = false;
    for (const auto& s : solutions) duplicate = duplicate || (s - q).norm() < 1e-6;
    if (!duplicate) solutions.push_back(q);
  }
  std::sort(solutions.begin(), solutions.end(), [&](const JointVector& a, const JointVector& b) {
    return (a - seed).squaredNorm() < (b - seed).squaredNorm();
  });
  return solutions;
}

std::vector<JointVector> SimArm::numeric_ik(const Eigen::Isometry3d& T_base_tip, const JointVector& seed) const {
  // Damped least squares from the seed, then from random restarts. A fixed generator keeps the
  // answer a pure function of (pose, seed): no hidden randomness.
  Rng rng(0x51a4e11ULL);
  std::vector<JointVector> found;
  const auto limits = joint_limits();
  for (int attempt = 0; attempt <= config_.numeric_ik_restarts; ++attempt) {
    JointVector q = seed;
    if (attempt > 0)
      for (int i = 0; i < dof(); ++i)
        q[i] = uniform_real(rng, limits[i].lower, limits[i].upper);
    for (int iteration = 0; iteration < 300; ++iteration) {
      const Eigen::Isometry3d T = model_.tip_pose(q);
      Eigen::Matrix<double, 6, 1> error;
      error.head<3>() = T_base_tip.translation() - T.translation();
      const Eigen::AngleAxisd aa(T_base_tip.linear() * T.linear().transpose());
      error.tail<3>() = aa.angle() * aa.axis();
      if (error.norm() < 1e-10) break;
      const auto J = model_.tip_jacobian(q);
      const double lambda2 = 1e-4;
      const Eigen::Matrix<double, 6, 6> A = J * J.transpose() + lambda2 * Eigen::Matrix<double, 6, 6>::Identity();
      const JointVector dq = J.transpose() * A.ldlt().solve(error);
      q += dq;
      for (int i = 0; i < dof(); ++i) q[i] = std::clamp(q[i], limits[i].lower, limits[i].upper);
    }
    if (pose_error(model_.tip_pose(q), T_base_tip) < 1e-7) found.push_back(q);
  }
  return found;
}

ExecutionResult SimArm::execute(const Trajectory& path) {
  ExecutionResult result;
  if (path.waypoints.empty()) {
    result.status = Status::invalid_input;
    result.message = "sim_arm: empty trajectory";
    return result;
  }
  const auto limits = joint_limits();
  auto ws = acquire();
  auto stop = [&](const JointVector& reached, double t, const std::string& why) {
    result.status = Status::no_result;
    result.reached = reached;
    result.duration_s = t;
    result.message = why;
  };
  result.reached = path.waypoints.front();
  double t = 0.0;
  int checks = 0;
  bool stopped = false;
  if (path.waypoints.front().size() != dof() || check(path.waypoints.front(), *ws, nullptr)) {
    stop(path.waypoints.front(), 0.0, "sim_arm: the trajectory starts in collision (or has the wrong size)");
    stopped = true;
  }
  for (std::size_t w = 1; w < path.waypoints.size() && !stopped; ++w) {
    const JointVector& a = path.waypoints[w - 1];
    const JointVector& b = path.waypoints[w];
    if (b.size() != dof() || !model_.within_limits(b)) {
      stop(a, t, "sim_arm: waypoint " + std::to_string(w) + " is outside the joint limits");
      stopped = true;
      break;
    }
    // Time-parameterised at full speed of the slowest-bound joint (no acceleration limits known:
    // ur_description says they are not public).
    double duration = 0.0, largest_step = 0.0;
    for (int i = 0; i < dof(); ++i) {
      duration = std::max(duration, std::abs(b[i] - a[i]) / limits[i].max_velocity);
      largest_step = std::max(largest_step, std::abs(b[i] - a[i]));
    }
    const int steps = std::max(1, static_cast<int>(std::ceil(largest_step / config_.execution_check_step_rad)));
    JointVector previous = a;
    for (int k = 1; k <= steps; ++k) {
      const double s = static_cast<double>(k) / steps;
      const JointVector q = a + s * (b - a);
      ++checks;
      if (check(q, *ws, nullptr)) {
        std::ostringstream why;
        why << "sim_arm: collision during execution at t = " << (t + s * duration) << " s (segment " << w << ")";
        stop(previous, t + (k - 1) * duration / steps, why.str());
        stopped = true;
        break;
      }
      previous = q;
    }
    if (!stopped) t += duration;
  }
  release(std::move(ws));
  if (!stopped) {
    result.status = Status::ok;
    result.reached = path.waypoints.back();
    result.duration_s = t;
  }
  result.diagnostics.values["collision_checks"] = checks;
  result.diagnostics.values["duration_s"] = result.duration_s;
  return result;
}

}  // namespace graspbench::sim_arm
