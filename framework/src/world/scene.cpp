// Scene files (docs/scenes.md): strict parsing, stable resting poses and seeded sampling.
#include <graspbench/config.hpp>
#include <graspbench/error.hpp>
#include <graspbench/mesh.hpp>
#include <graspbench/rng.hpp>
#include <graspbench/scene.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <limits>
#include <set>

namespace fs = std::filesystem;

namespace graspbench {

namespace {

/// Whether an optional key is given; marks it as known, so a typo's "did you mean" can name it.
bool present(const ConfigMap& map, const std::string& key) { return map.optional_node(key).IsDefined(); }


/// How an object's pose is drawn at sample() time.
struct Placement {
  Eigen::Vector2d xy_table_m = Eigen::Vector2d::Zero();      ///< centre in the table-top frame
  Eigen::Vector2d xy_jitter_m = Eigen::Vector2d::Zero();     ///< ± uniform half-range
  std::optional<double> yaw_rad;                             ///< fixed yaw; random in [-pi, pi) when unset
  bool random_stable = false;                                ///< false: the modelled (upright) orientation
  std::vector<RestingPose> rests;                            ///< when random_stable
};

struct ObjectEntry {
  ObjectModel model;
  std::optional<Eigen::Isometry3d> T_world_object;  ///< given pose
  std::optional<Placement> placement;               ///< sampled pose
  int line = 0;
};

}  // namespace

struct SceneFileData {
  std::string name;
  fs::path file;
  std::optional<Table> table;
  std::vector<ObjectEntry> objects;
  std::vector<Obstacle> obstacles;
  std::vector<CameraView> cameras;
  int target_object = 0;
  Eigen::Isometry3d T_world_robot_base = Eigen::Isometry3d::Identity();
  double min_gap_m = 0.01;
};

// ---------------------------------------------------------------------------------------------
// Mass properties and stable poses.

Eigen::Vector3d centre_of_mass(const Mesh& mesh) {
  // Sum of signed tetrahedra (origin, triangle): volume and first moment.
  double volume6 = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices_m[t[0]];
    const Eigen::Vector3d& b = mesh.vertices_m[t[1]];
    const Eigen::Vector3d& c = mesh.vertices_m[t[2]];
    const double v6 = a.dot(b.cross(c));
    volume6 += v6;
    moment += v6 * (a + b + c) / 4.0;
  }
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& v : mesh.vertices_m) mean += v;
  if (!mesh.vertices_m.empty()) mean /= static_cast<double>(mesh.vertices_m.size());
  const MeshCheck check = check_mesh(mesh);
  const double extent = (check.max_m - check.min_m).maxCoeff();
  if (!check.closed || std::abs(volume6) < 1e-9 * extent * extent * extent) return mean;
  return moment / volume6;
}

namespace {

/// Solid angle of triangle (a, b, c) seen from the origin (Van Oosterom & Strackee 1983).
double solid_angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const double la = a.norm(), lb = b.norm(), lc = c.norm();
  const double num = a.dot(b.cross(c));
  const double den = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
  return std::abs(2.0 * std::atan2(num, den));
}

bool inside_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                     const Eigen::Vector3d& c, const Eigen::Vector3d& n, double margin) {
  // Signed distances of p to the three edges, in the face plane (positive inside).
  const Eigen::Vector3d* v[3] = {&a, &b, &c};
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d e = *v[(k + 1) % 3] - *v[k];
    const Eigen::Vector3d inward = n.cross(e).normalized();
    if ((p - *v[k]).dot(inward) < -margin) return false;
  }
  return true;
}

}  // namespace

std::vector<RestingPose> stable_resting_poses(const Mesh& mesh) {
  const MeshCheck check = check_mesh(mesh);
  const double extent = (check.max_m - check.min_m).maxCoeff();
  const Eigen::Vector3d com = centre_of_mass(mesh);
  // Unique vertices only (duplicates make the hull's visibility tests noisier).
  std::vector<Eigen::Vector3d> pts;
  {
    std::set<std::tuple<long long, long long, long long>> seen;
    const double cell = extent * 1e-7;
    for (const auto& v : mesh.vertices_m) {
      auto key = std::make_tuple(std::llround(v.x() / cell), std::llround(v.y() / cell), std::llround(v.z() / cell));
      if (seen.insert(key).second) pts.push_back(v);
    }
  }
  const std::vector<Eigen::Vector3i> hull = convex_hull_triangles(pts);
  // Group hull triangles into planar faces (normals within ~0.06 degrees, same offset).
  struct Plane {
    Eigen::Vector3d n;
    double d;
    std::vector<int> tris;
  };
  std::vector<Plane> planes;
  for (int t = 0; t < static_cast<int>(hull.size()); ++t) {
    const Eigen::Vector3d& a = pts[hull[t][0]];
    const Eigen::Vector3d& b = pts[hull[t][1]];
    const Eigen::Vector3d& c = pts[hull[t][2]];
    Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() <= 1e-12 * extent * extent) continue;  // Qhull's triangulation may leave slivers
    n.normalize();
    const double d = n.dot(a);
    bool merged = false;
    for (auto& pl : planes) {
      if (pl.n.dot(n) > 1.0 - 5e-7 && std::abs(pl.d - d) < 1e-6 * extent) {
        pl.tris.push_back(t);
        merged = true;
        break;
      }
    }
    if (!merged) planes.push_back({n, d, {t}});
  }
  std::vector<RestingPose> poses;
  double total = 0.0;
  for (const auto& pl : planes) {
    const Eigen::Vector3d p = com - (pl.n.dot(com) - pl.d) * pl.n;  // projection of the COM
    bool stable = false;
    double omega = 0.0;
    for (int t : pl.tris) {
      const Eigen::Vector3d& a = pts[hull[t][0]];
      const Eigen::Vector3d& b = pts[hull[t][1]];
      const Eigen::Vector3d& c = pts[hull[t][2]];
      // A small negative margin accepts a COM on a shared edge inside the face.
      if (inside_triangle(p, a, b, c, pl.n, 1e-9 * extent)) stable = true;
      omega += solid_angle(a - com, b - com, c - com);
    }
    if (!stable) continue;
    RestingPose pose;
    pose.support_normal_object = pl.n;
    // Rotation taking the face's outward normal to world -z (the table pushes back along +z).
    pose.R_world_object = Eigen::Quaterniond::FromTwoVectors(pl.n, -Eigen::Vector3d::UnitZ()).toRotationMatrix();
    pose.probability = omega;
    total += omega;
    poses.push_back(pose);
  }
  for (auto& p : poses) p.probability = total > 0 ? p.probability / total : 1.0 / poses.size();
  std::stable_sort(poses.begin(), poses.end(),
                   [](const RestingPose& a, const RestingPose& b) { return a.probability > b.probability; });
  return poses;
}

// ---------------------------------------------------------------------------------------------
// Parsing.

CameraIntrinsics load_camera_intrinsics(const fs::path& file) {
  const YAML::Node root = load_yaml_file(file);
  if (!root.IsMap()) throw ConfigError(file, yaml_line(root), "", "", "a camera file must be a mapping");
  ConfigMap map(root, file);
  CameraIntrinsics k;
  map.get_string("name", "");
  map.get_string("description", "");
  k.width_px = static_cast<std::uint32_t>(map.get_int("width_px", 1, 16384));
  k.height_px = static_cast<std::uint32_t>(map.get_int("height_px", 1, 16384));
  k.fx_px = map.get_real("fx_px", 1e-3, 1e6);
  k.fy_px = map.get_real("fy_px", 1e-3, 1e6);
  k.cx_px = map.get_real("cx_px", (k.width_px - 1) / 2.0, -1e4, 1e5);
  k.cy_px = map.get_real("cy_px", (k.height_px - 1) / 2.0, -1e4, 1e5);
  k.min_range_m = map.get_real("min_range_m", 0.0, 1e3);
  k.max_range_m = map.get_real("max_range_m", 0.0, 1e3);
  if (k.max_range_m <= k.min_range_m) throw map.error("max_range_m", "must be greater than min_range_m");
  map.finish();
  return k;
}

namespace {

CameraIntrinsics read_intrinsics(const ConfigMap& map) {
  const YAML::Node node = map.optional_node("intrinsics");
  if (!node.IsDefined()) return CameraIntrinsics{};
  if (node.IsScalar()) return load_camera_intrinsics(map.get_path("intrinsics"));
  throw map.error("intrinsics", "must be the path of a camera file (configs/cameras/*.yaml)");
}

/// Optical frame looking from `eye` at `target`: +z forward, +x right, +y down (world up = `up`).
Eigen::Isometry3d look_at(const ConfigMap& map) {
  const Eigen::Vector3d eye = map.get_vector3("eye_m");
  const Eigen::Vector3d target = map.get_vector3("target_m");
  const Eigen::Vector3d up = map.get_vector3("up", Eigen::Vector3d::UnitZ());
  map.finish();
  const Eigen::Vector3d z = target - eye;
  if (z.norm() < 1e-9) throw map.error("target_m", "must differ from eye_m");
  const Eigen::Vector3d zn = z.normalized();
  Eigen::Vector3d x = zn.cross(up);
  if (x.norm() < 1e-6) throw map.error("up", "must not be parallel to the viewing direction");
  x.normalize();
  const Eigen::Vector3d y = zn.cross(x);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = y;
  T.linear().col(2) = zn;
  T.translation() = eye;
  return T;
}

ObjectModel load_object_at(const ConfigMap& map, const std::string& key) {
  const fs::path file = map.get_path(key);
  try {
    return load_object(file);
  } catch (const ConfigError&) {
    throw;
  } catch (const Error& e) {
    throw map.error(key, e.what());
  }
}

Placement read_placement(const ConfigMap& pm, const ObjectModel& model) {
  Placement p;
  const auto xy = pm.get_reals("xy_m", 2);
  p.xy_table_m = {xy[0], xy[1]};
  if (present(pm, "xy_jitter_m")) {
    const auto j = pm.get_reals("xy_jitter_m", 2);
    if (j[0] < 0 || j[1] < 0) throw pm.error("xy_jitter_m", "must not be negative");
    p.xy_jitter_m = {j[0], j[1]};
  }
  if (present(pm, "yaw_rad")) p.yaw_rad = pm.get_real("yaw_rad", -10.0, 10.0);
  const std::string rest = pm.get_string("rest", "upright");
  if (rest == "random_stable") {
    p.random_stable = true;
  } else if (rest != "upright") {
    throw pm.error("rest", "must be 'upright' (the modelled orientation) or 'random_stable'");
  }
  pm.finish();
  if (p.random_stable) {
    p.rests = stable_resting_poses(model.mesh_object);
    if (p.rests.empty()) throw pm.error("rest", "object '" + model.name + "' has no stable resting face");
  }
  return p;
}

void read_obstacles(const ConfigMap& map, SceneFileData* data) {
  if (!present(map, "obstacles")) return;
  const YAML::Node list = map.get_sequence("obstacles");
  for (std::size_t i = 0; i < list.size(); ++i) {
    ConfigMap om(list[i], data->file, map.child_path("obstacles") + "[" + std::to_string(i) + "]");
    if (!list[i].IsMap()) throw om.error_here("each obstacle must be a mapping");
    Obstacle o;
    o.name = om.get_string("name");
    o.T_world_obstacle = om.get_pose("pose");
    const bool has_box = present(om, "box_size_m"), has_mesh = present(om, "mesh");
    if (has_box == has_mesh) throw om.error_here("give exactly one of box_size_m and mesh");
    if (has_box) {
      o.box_size_m = om.get_vector3("box_size_m");
      if ((o.box_size_m.array() <= 0).any()) throw om.error("box_size_m", "every edge must be positive");
    } else {
      const double scale = om.get_real("mesh_scale_to_m", 1.0, 1e-9, 1e3);
      const fs::path file = om.get_path("mesh");
      try {
        o.mesh = load_mesh(file, scale);
      } catch (const Error& e) {
        throw om.error("mesh", e.what());
      }
    }
    om.finish();
    data->obstacles.push_back(std::move(o));
  }
}

std::shared_ptr<SceneFileData> parse_scene(const fs::path& file, const std::optional<fs::path>& target_file) {
  auto data = std::make_shared<SceneFileData>();
  data->file = file;
  const YAML::Node root = load_yaml_file(file);
  if (!root.IsMap()) throw ConfigError(file, yaml_line(root), "", "", "a scene file must be a mapping");
  ConfigMap map(root, file);
  data->name = map.get_string("name", file.stem().string());
  map.get_string("description", "");
  data->T_world_robot_base = map.get_pose("robot_base_pose", Eigen::Isometry3d::Identity());
  data->min_gap_m = map.get_real("min_object_gap_m", 0.01, 0.0, 1.0);

  if (present(map, "table")) {
    ConfigMap tm = map.get_map("table");
    Table t;
    t.T_world_top = tm.get_pose("pose");
    const auto size = tm.get_reals("size_m", 2);
    if (size[0] <= 0 || size[1] <= 0) throw tm.error("size_m", "must be positive");
    t.size_m = {size[0], size[1]};
    t.thickness_m = tm.get_real("thickness_m", 0.04, 1e-4, 10.0);
    t.friction = tm.get_real("friction", 0.8, 0.0, 10.0);
    tm.finish();
    data->table = t;
  }

  const YAML::Node objects = map.get_sequence("objects");
  int target = -1;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const std::string path = map.child_path("objects") + "[" + std::to_string(i) + "]";
    ConfigMap om(objects[i], file, path);
    if (!objects[i].IsMap()) throw om.error_here("each object must be a mapping {object, pose | placement}");
    ObjectEntry e;
    e.line = yaml_line(objects[i]);
    e.model = load_object_at(om, "object");
    if (om.get_bool("target", false)) {
      if (target >= 0) throw om.error("target", "only one object can be the target");
      target = static_cast<int>(i);
    }
    const bool has_pose = present(om, "pose"), has_placement = present(om, "placement");
    if (has_pose == has_placement) throw om.error_here("give exactly one of pose (world frame) and placement");
    if (has_pose) {
      e.T_world_object = om.get_pose("pose");
    } else {
      if (!data->table) throw om.error("placement", "placement needs a table in the scene");
      e.placement = read_placement(om.get_map("placement"), e.model);
    }
    om.finish();
    data->objects.push_back(std::move(e));
  }
  if (data->objects.empty()) throw map.error("objects", "must list at least one object");
  data->target_object = std::max(target, 0);

  read_obstacles(map, data.get());

  const YAML::Node cameras = map.get_sequence("cameras");
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    ConfigMap cm(cameras[i], file, map.child_path("cameras") + "[" + std::to_string(i) + "]");
    if (!cameras[i].IsMap()) throw cm.error_here("each camera must be a mapping");
    CameraView view;
    view.name = cm.get_string("name", "camera" + std::to_string(i));
    view.intrinsics = read_intrinsics(cm);
    const bool has_pose = present(cm, "pose"), has_look = present(cm, "look_at");
    if (has_pose == has_look) throw cm.error_here("give exactly one of pose (optical frame in world) and look_at");
    view.T_world_camera = has_pose ? cm.get_pose("pose") : look_at(cm.get_map("look_at"));
    cm.finish();
    data->cameras.push_back(view);
  }
  if (data->cameras.empty()) throw map.error("cameras", "must list at least one camera");
  map.finish();

  if (target_file) {
    ObjectEntry& e = data->objects[data->target_object];
    e.model = load_object(*target_file);
    if (e.placement && e.placement->random_stable) {
      e.placement->rests = stable_resting_poses(e.model.mesh_object);
      if (e.placement->rests.empty()) {
        throw Error("object '" + target_file->string() + "' has no stable resting face (scene " + file.string() + ")");
      }
    }
  }
  return data;
}

/// Radius of the object's footprint about its origin's vertical axis, after rotation R.
double footprint_radius(const Mesh& mesh, const Eigen::Matrix3d& R) {
  double r = 0.0;
  for (const auto& v : mesh.vertices_m) r = std::max(r, (R * v).head<2>().norm());
  return r;
}

}  // namespace

SceneFile::SceneFile(const fs::path& file, const std::optional<fs::path>& target_object_file)
    : data_(parse_scene(file, target_object_file)) {}

const std::string& SceneFile::name() const { return data_->name; }

Scene SceneFile::sample(Rng& rng) const {
  const SceneFileData& d = *data_;
  Scene scene;
  scene.name = d.name;
  scene.source_file = d.file.string();
  scene.table = d.table;
  scene.obstacles = d.obstacles;
  scene.cameras = d.cameras;
  scene.target_object = d.target_object;
  scene.T_world_robot_base = d.T_world_robot_base;

  // Footprints already placed (world xy centre, radius) so sampled objects do not overlap.
  std::vector<std::pair<Eigen::Vector2d, double>> placed;
  for (const auto& e : d.objects) {
    if (!e.T_world_object) continue;
    placed.emplace_back(e.T_world_object->translation().head<2>(),
                        footprint_radius(e.model.mesh_object, e.T_world_object->linear()));
  }
  for (const auto& e : d.objects) {
    SceneObject so;
    so.model = e.model;
    if (e.T_world_object) {
      so.T_world_object = *e.T_world_object;
      scene.objects.push_back(std::move(so));
      continue;
    }
    const Placement& p = *e.placement;
    const Table& table = *d.table;
    constexpr int kAttempts = 200;
    bool ok = false;
    for (int attempt = 0; attempt < kAttempts && !ok; ++attempt) {
      // Draw order is fixed (rest, yaw, x, y) so a seed always gives the same scene.
      Eigen::Matrix3d R_rest = Eigen::Matrix3d::Identity();
      if (p.random_stable) {
        const double u = uniform01(rng);
        double acc = 0.0;
        R_rest = p.rests.back().R_world_object;
        for (const auto& r : p.rests) {
          acc += r.probability;
          if (u < acc) {
            R_rest = r.R_world_object;
            break;
          }
        }
      }
      const double yaw = p.yaw_rad ? *p.yaw_rad : (uniform01(rng) * 2.0 - 1.0) * M_PI;
      const Eigen::Vector2d xy = p.xy_table_m + Eigen::Vector2d((uniform01(rng) * 2.0 - 1.0) * p.xy_jitter_m.x(),
                                                               (uniform01(rng) * 2.0 - 1.0) * p.xy_jitter_m.y());
      const Eigen::Matrix3d R_top_object = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * R_rest;
      // Lowest point on the table top (table-top frame z = 0).
      double min_z = std::numeric_limits<double>::infinity();
      for (const auto& v : e.model.mesh_object.vertices_m) min_z = std::min(min_z, (R_top_object * v).z());
      Eigen::Isometry3d T_top_object = Eigen::Isometry3d::Identity();
      T_top_object.linear() = R_top_object;
      T_top_object.translation() = Eigen::Vector3d(xy.x(), xy.y(), -min_z);
      const Eigen::Isometry3d T_world_object = table.T_world_top * T_top_object;
      const double radius = footprint_radius(e.model.mesh_object, T_world_object.linear());
      const Eigen::Vector2d c = T_world_object.translation().head<2>();
      ok = std::all_of(placed.begin(), placed.end(), [&](const auto& q) {
        return (q.first - c).norm() >= q.second + radius + d.min_gap_m;
      });
      // A fixed, jitter-free placement cannot move: accept it and let the author see the overlap.
      if (!ok && p.xy_jitter_m.isZero() && p.yaw_rad && !p.random_stable) ok = true;
      if (ok) {
        so.T_world_object = T_world_object;
        placed.emplace_back(c, radius);
      }
    }
    if (!ok) {
      throw Error("scene '" + d.file.string() + "' line " + std::to_string(e.line) + ": could not place object '" +
                  e.model.name + "' without overlap in " + std::to_string(kAttempts) +
                  " attempts; widen xy_jitter_m or move it");
    }
    scene.objects.push_back(std::move(so));
  }
  return scene;
}

}  // namespace graspbench
