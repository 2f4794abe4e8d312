#include "wrench_checker.hpp"

#include <graspbench/error.hpp>

#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

namespace graspbench::wrench_check {

// ---------------------------------------------------------------------------------------------
// Parameters
// ---------------------------------------------------------------------------------------------

namespace {
/// Every parameter, declared once: the descriptor's ParamSpecs and the read-back both come from it.
void describe(graspbench::ParamVisitor& v, CheckConfig& c) {
  v.real("finger_friction", c.finger_friction, "", 0.0, 5.0,
         "Finger Coulomb coefficient; the contact's is its product with the object's (bullet_check's rule).");
  v.integer("friction_cone_edges", c.friction_cone_edges, 3, 64,
            "Edges of each linearised friction cone; more approximate the cone better and cost hull time.");
  v.choice("contact_model", c.contact_model,
           {{"soft_finger", ContactModel::soft_finger}, {"point", ContactModel::point},
            {"frictionless", ContactModel::frictionless}},
           "soft_finger: cone plus torsion about the normal; point: Coulomb cone only; frictionless: normal only.");
  v.real("finger_patch_radius_m", c.patch_radius_m, "m", 0.0, 0.1,
         "Soft finger: circular patch radius; torsion limit (2/3) mu a per newton (uniform pressure).");
  v.real("characteristic_length_m", c.characteristic_length_m, "m", 0.0, 10.0,
         "Torques are divided by it in the GWS; 0: the object's largest vertex distance from its centre of mass (GraspIt!).");
  v.real("patch_tolerance_m", c.closing.patch_tolerance_m, "m", 0.0, 0.01,
         "Mesh features this close behind a link's first touch join its contact patch (the contact is its centroid).");
  v.real("proximal_max_angle_rad", c.closing.proximal_max_angle_rad, "rad", 0.1, 3.0,
         "Travel of the proximal hinge from open (bullet_check's default).");
  v.real("distal_max_angle_rad", c.closing.distal_max_angle_rad, "rad", 0.0, 3.0,
         "Travel of the distal hinge relative to the proximal phalanx (bullet_check's default).");
  v.boolean("couple_fingers", c.closing.couple_fingers,
            "One actuator turns both under-actuated fingers alike: the gripper shifts along y_G until both touch at one angle (bullet_check's).");
  v.real("pregrasp_offset_m", c.pregrasp_offset_m, "m", 0.0, 1.0,
         "Approach start, back from the grasp along -z_G; the swept approach must be free (bullet_check's default).");
  v.real("approach_clearance_m", c.approach_clearance_m, "m", 0.0, 0.01,
         "The open gripper closer than this to the object, table or obstacles on the approach collides (0: touching).");
  v.list("shake_directions_grasp", c.shake_directions_grasp, "",
         "Tug directions in the grasp frame as x,y,z triplets (normalised); bullet_check's five by default.");
  v.real("shake_force_scale", c.shake_force_scale, "", 0.0, 100.0,
         "Tug force as a multiple of the object's weight (bullet_check's default 1).");
  v.integer("linf_max_points", c.linf_max_points, 0, 1000000,
            "L-infinity epsilon: two soft fingers exactly from face pairs; otherwise the largest Minkowski sum (prod of wrenches + 1 per contact) hulled, above: not computed; 0: off.");
}
}  // namespace

std::vector<ParamSpec> param_specs() { return graspbench::param_specs(describe); }

CheckConfig config_from_params(const ParamSet& p) {
  CheckConfig c = graspbench::read_config(describe, p);
  if (c.shake_directions_grasp.size() % 3 != 0) {
    throw Error("wrench_check: shake_directions_grasp must hold x,y,z triplets, got " +
                std::to_string(c.shake_directions_grasp.size()) + " numbers");
  }
  for (std::size_t i = 0; i < c.shake_directions_grasp.size(); i += 3) {
    const Eigen::Vector3d d(c.shake_directions_grasp[i], c.shake_directions_grasp[i + 1], c.shake_directions_grasp[i + 2]);
    if (!(d.norm() > 0)) throw Error("wrench_check: shake direction " + std::to_string(i / 3) + " is zero");
  }
  return c;
}

// ---------------------------------------------------------------------------------------------
// The check
// ---------------------------------------------------------------------------------------------

namespace {

using Vec3 = Eigen::Vector3d;
constexpr double kGravity = 9.81;  // bullet_check's [m/s^2]

CheckResult invalid(const std::string& message) {
  CheckResult r;
  r.status = Status::invalid_input;
  r.message = "wrench_check: " + message;
  return r;
}

std::string gripper_problem(const GripperModel& g) {
  std::ostringstream o;
  if (!(g.finger_thickness_m > 0)) o << "finger_thickness_m = " << g.finger_thickness_m << " must be > 0; ";
  if (!(g.palm_size_m.minCoeff() > 0)) o << "palm_size_m has a non-positive edge; ";
  if (!(g.max_grip_force_n > 0)) o << "max_grip_force_n = " << g.max_grip_force_n << " must be > 0; ";
  if (g.finger_count != 2 && g.finger_count != 3) o << "finger_count = " << g.finger_count << " (2 or 3 fingers are modelled); ";
  if (g.type == GripperType::parallel_jaw) {
    if (!(g.max_opening_m > 0)) o << "parallel jaw max_opening_m = " << g.max_opening_m << " must be > 0; ";
    if (!(g.finger_depth_m > 0)) o << "parallel jaw finger_depth_m = " << g.finger_depth_m << " must be > 0; ";
  } else {
    if (!(g.max_opening_m > 0)) o << "under-actuated max_opening_m = " << g.max_opening_m << " must be > 0; ";
    if (!(g.proximal_length_m > 0)) o << "proximal_length_m = " << g.proximal_length_m << " must be > 0; ";
    if (!(g.distal_length_m > 0)) o << "distal_length_m = " << g.distal_length_m << " must be > 0; ";
  }
  return o.str();
}

/// Oriented box: centre, axes (columns), half extents.
struct Obb {
  Vec3 centre;
  Eigen::Matrix3d R;
  Vec3 half;
};

/// Separating-axis test of two oriented boxes (15 axes); touching counts.
bool obb_overlap(const Obb& a, const Obb& b) {
  const Eigen::Matrix3d R = a.R.transpose() * b.R;
  const Eigen::Matrix3d AbsR = R.cwiseAbs().array() + 1e-12;
  const Vec3 t = a.R.transpose() * (b.centre - a.centre);
  for (int i = 0; i < 3; ++i) {
    if (std::abs(t[i]) > a.half[i] + AbsR.row(i).dot(b.half)) return false;
    if (std::abs(R.col(i).dot(t)) > AbsR.col(i).dot(a.half) + b.half[i]) return false;
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double ra = a.half[i1] * AbsR(i2, j) + a.half[i2] * AbsR(i1, j);
      const double rb = b.half[j1] * AbsR(i, j2) + b.half[j2] * AbsR(i, j1);
      if (std::abs(t[i2] * R(i1, j) - t[i1] * R(i2, j)) > ra + rb) return false;
    }
  }
  return true;
}

/// The boxes swept by the open gripper from the pre-grasp pose to the grasp (along +z_G),
/// grown by the clearance.
std::vector<BoxG> swept_boxes(const GripperModel& g, const Grasp& grasp, const CheckConfig& config) {
  std::vector<BoxG> boxes = open_gripper_boxes(g, grasp);
  for (auto& b : boxes) {
    b.centre.z() -= 0.5 * config.pregrasp_offset_m;
    b.half.z() += 0.5 * config.pregrasp_offset_m;
    b.half.array() += config.approach_clearance_m;
  }
  return boxes;
}

/// First swept box (0 = palm) meeting a triangle of `mesh` placed at T_G_mesh, or -1.
int mesh_collision(const std::vector<BoxG>& boxes, const Mesh& mesh, const Eigen::Isometry3d& T_G_mesh) {
  std::vector<Vec3> V(mesh.vertices_m.size());
  for (std::size_t i = 0; i < V.size(); ++i) V[i] = T_G_mesh * mesh.vertices_m[i];
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    const Vec3 lo = boxes[b].centre - boxes[b].half, hi = boxes[b].centre + boxes[b].half;
    for (const auto& t : mesh.triangles) {
      const Vec3 &p = V[t[0]], &q = V[t[1]], &r = V[t[2]];
      if ((p.array() < lo.array() && q.array() < lo.array() && r.array() < lo.array()).any()) continue;
      if ((p.array() > hi.array() && q.array() > hi.array() && r.array() > hi.array()).any()) continue;
      if (box_overlaps_triangle(boxes[b], p, q, r)) return static_cast<int>(b);
    }
  }
  return -1;
}

int box_collision(const std::vector<BoxG>& boxes, const Obb& world_box_G) {
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    if (obb_overlap({boxes[b].centre, Eigen::Matrix3d::Identity(), boxes[b].half}, world_box_G)) return static_cast<int>(b);
  }
  return -1;
}

Obb obb_in_G(const Eigen::Isometry3d& T_G_world, const Eigen::Isometry3d& T_world_centre, const Vec3& half) {
  const Eigen::Isometry3d T = T_G_world * T_world_centre;
  return {T.translation(), T.linear(), half};
}

/// Where the approach collides: sets diagnostics and returns true.
bool approach_collides(const Scene& scene, int object_index, const std::vector<BoxG>& boxes,
                       const Eigen::Isometry3d& T_G_world, Diagnostics& diag) {
  auto hit = [&](int box, bool object) {
    if (box < 0) return false;
    diag.values["approach_collision_palm"] = box == 0 ? 1.0 : 0.0;
    diag.values["approach_collision_object"] = object ? 1.0 : 0.0;
    return true;
  };
  const SceneObject& target = scene.objects[static_cast<std::size_t>(object_index)];
  if (hit(mesh_collision(boxes, target.model.mesh_object, T_G_world * target.T_world_object), true)) return true;
  if (scene.table) {
    const Table& t = *scene.table;
    Eigen::Isometry3d T_world_centre = t.T_world_top;
    T_world_centre.translation() -= t.T_world_top.linear().col(2) * (0.5 * t.thickness_m);
    const Vec3 half(0.5 * t.size_m.x(), 0.5 * t.size_m.y(), 0.5 * t.thickness_m);
    if (hit(box_collision(boxes, obb_in_G(T_G_world, T_world_centre, half)), false)) return true;
  }
  for (const auto& ob : scene.obstacles) {
    if (ob.mesh) {
      if (hit(mesh_collision(boxes, *ob.mesh, T_G_world * ob.T_world_obstacle), false)) return true;
    } else if (ob.box_size_m.minCoeff() > 0) {
      if (hit(box_collision(boxes, obb_in_G(T_G_world, ob.T_world_obstacle, 0.5 * ob.box_size_m)), false)) return true;
    }
  }
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (static_cast<int>(i) == object_index) continue;
    if (hit(mesh_collision(boxes, scene.objects[i].model.mesh_object, T_G_world * scene.objects[i].T_world_object), false)) {
      return true;
    }
  }
  return false;
}

/// The loads bullet_check applies, as wrenches on the object in G (N, N m about the centre of
/// mass): gravity during the lift, then gravity plus each tug.
std::vector<Wrench> protocol_loads(const CheckConfig& config, double mass_kg, const Eigen::Matrix3d& R_G_world) {
  const Vec3 weight_G = R_G_world * Vec3(0, 0, -mass_kg * kGravity);
  std::vector<Wrench> loads;
  Wrench w = Wrench::Zero();
  w.head<3>() = weight_G;
  loads.push_back(w);
  const double tug_n = config.shake_force_scale * mass_kg * kGravity;
  for (std::size_t k = 0; k + 2 < config.shake_directions_grasp.size(); k += 3) {
    const Vec3 d(config.shake_directions_grasp[k], config.shake_directions_grasp[k + 1], config.shake_directions_grasp[k + 2]);
    w.head<3>() = weight_G + tug_n * d.normalized();
    loads.push_back(w);
  }
  return loads;
}

/// GraspIt!'s L-infinity epsilon, or NaN when not computed: exactly from the face pairs for two
/// soft fingers, else from Qhull on the Minkowski sum when it has at most `max_points` points
/// (0 turns the L-infinity epsilon off). Wrenches spanning fewer than 6 dimensions give 0.
double linf_epsilon(const Wrenches& scaled, const std::vector<int>& contact_of, int contacts, const WrenchModel& model,
                    const HullQuality& l1, long max_points) {
  if (max_points <= 0) return std::nan("");
  if (l1.rank < 6) return 0.0;
  if (contacts == 2) {
    const double epsilon = epsilon_linf_two_contacts(scaled, contact_of, model);
    if (!std::isnan(epsilon)) return epsilon;
  }
  const Wrenches sums = minkowski_sum_with_zero(scaled, contact_of, contacts, max_points);
  return sums.cols() > 0 ? hull_quality(sums).epsilon : std::nan("");
}

}  // namespace

CheckResult run_check(const CheckConfig& config, const CheckRequest& request) {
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
    const SceneObject& target = scene.objects[static_cast<std::size_t>(request.object_index)];
    const Mesh& mesh = target.model.mesh_object;
    if (mesh.triangles.empty()) return invalid("object '" + target.model.name + "' has no mesh");
    if (!(target.model.mass_kg > 0)) return invalid("object '" + target.model.name + "' has mass_kg <= 0");
    const GripperModel& gripper = *request.gripper;
    if (const std::string problem = gripper_problem(gripper); !problem.empty()) {
      return invalid("gripper '" + gripper.name + "': " + problem);
    }
    if (!request.grasp->T_world_grasp.matrix().allFinite()) return invalid("the grasp pose is not finite");

    CheckResult result;
    Diagnostics& diag = result.diagnostics;
    Eigen::Isometry3d T_world_grasp = request.grasp->T_world_grasp;
    T_world_grasp.linear() = Eigen::Quaterniond(T_world_grasp.linear()).normalized().toRotationMatrix();
    const Eigen::Isometry3d T_G_world = T_world_grasp.inverse();

    // ---- Approach: the open gripper's swept boxes against the world.
    auto t_phase = Clock::now();
    const bool collides = approach_collides(scene, request.object_index, swept_boxes(gripper, *request.grasp, config),
                                            T_G_world, diag);
    diag.add_time("approach", seconds_since(t_phase));
    if (collides) {
      result.outcome = CheckOutcome::approach_collision;
      return result;
    }

    // ---- Close on the mesh at its true pose.
    t_phase = Clock::now();
    const auto facts = cached_mesh_facts(mesh);
    const Eigen::Isometry3d T_G_object = T_G_world * target.T_world_object;
    std::vector<Vec3> V(mesh.vertices_m.size());
    for (std::size_t i = 0; i < V.size(); ++i) V[i] = T_G_object * mesh.vertices_m[i];
    const ClosingResult closed = close_gripper(gripper, *request.grasp, V, mesh, *facts, T_G_object.linear(), config.closing);
    diag.add_time("close", seconds_since(t_phase));
    result.contact_count = static_cast<int>(closed.contacts.size());
    diag.values["closing_shift_m"] = closed.shift_m;
    for (std::size_t s = 0; s < closed.joints.size(); ++s) {
      for (std::size_t j = 0; j < closed.joints[s].size(); ++j) {
        diag.values["joint_" + std::to_string(s) + "_" + std::to_string(j)] = closed.joints[s][j];
      }
    }
    if (closed.contacts.empty()) {
      result.outcome = CheckOutcome::no_contact;
      return result;
    }

    // ---- Grasp wrench space.
    t_phase = Clock::now();
    WrenchModel model;
    model.model = config.contact_model;
    model.cone_edges = config.friction_cone_edges;
    model.friction = target.model.friction * config.finger_friction;
    model.patch_radius_m = config.patch_radius_m;
    model.centre_of_mass_m = T_G_object * facts->centre_of_mass_m;
    const double length_m = config.characteristic_length_m > 0 ? config.characteristic_length_m
                                                               : std::max(facts->max_radius_m, 1e-6);
    std::vector<int> contact_of;
    const Wrenches W = primitive_wrenches(closed.contacts, model, &contact_of);
    Wrenches scaled = W;
    scaled.bottomRows<3>() /= length_m;
    const HullQuality l1 = hull_quality(scaled);
    diag.values["epsilon_l1"] = l1.epsilon;
    diag.values["volume"] = l1.volume;
    diag.values["force_closure"] = l1.force_closure ? 1.0 : 0.0;
    diag.values["gws_rank"] = l1.rank;
    diag.values["hull_facets"] = l1.facets;
    diag.values["wrenches"] = static_cast<double>(W.cols());
    diag.values["characteristic_length_m"] = length_m;
    diag.values["friction"] = model.friction;
    const double epsilon_linf = linf_epsilon(scaled, contact_of, static_cast<int>(closed.contacts.size()), model, l1,
                                             config.linf_max_points);
    if (!std::isnan(epsilon_linf)) diag.values["epsilon_linf"] = epsilon_linf;
    diag.values["linf_computed"] = std::isnan(epsilon_linf) ? 0.0 : 1.0;
    diag.add_time("gws", seconds_since(t_phase));

    // ---- Loads: can the grip force resist gravity and each tug?
    t_phase = Clock::now();
    std::vector<int> side_of(contact_of.size());
    for (std::size_t k = 0; k < contact_of.size(); ++k) side_of[k] = closed.contacts[static_cast<std::size_t>(contact_of[k])].side;
    LoadCapacity capacity(W, side_of, 2, gripper.max_grip_force_n);
    const std::vector<Wrench> loads = protocol_loads(config, target.model.mass_kg, T_G_world.linear());
    double min_margin = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < loads.size(); ++k) {
      const double scale = capacity.max_scale(loads[k]);
      const double force_n = loads[k].head<3>().norm();
      const double margin = std::isinf(scale) ? 1e9 : (scale - 1.0) * force_n;
      diag.values["load_margin_n_" + std::to_string(k)] = margin;
      min_margin = std::min(min_margin, margin);
    }
    diag.values["min_load_margin_n"] = min_margin;
    diag.add_time("loads", seconds_since(t_phase));

    result.outcome = !l1.force_closure ? CheckOutcome::no_force_closure
                     : min_margin < 0  ? CheckOutcome::insufficient_grip
                                       : CheckOutcome::success;
    return result;
  } catch (const std::exception& e) {
    CheckResult r;
    r.status = Status::error;
    r.message = std::string("wrench_check: ") + e.what();
    return r;
  }
}

}  // namespace graspbench::wrench_check
