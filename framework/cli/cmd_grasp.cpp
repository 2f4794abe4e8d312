// graspbench grasp: one grasp synthesis on a cloud file, for a quick look and for grasps.json.
// The synthesiser is loaded by name through the Registry, so this works for any synthesiser
// plugin; nothing here names one.
#include "command.hpp"

#include <graspbench/cloud_io.hpp>
#include <graspbench/config.hpp>
#include <graspbench/grasp_io.hpp>
#include <graspbench/gripper.hpp>
#include <graspbench/pipeline.hpp>
#include <graspbench/registry.hpp>
#include <graspbench/scene.hpp>

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace graspbench::cli {
namespace {

const char* const kGraspUsage =
    "usage: graspbench grasp --cloud CLOUD.pcd|.ply [--synthesiser NAME] [--gripper FILE]\n"
    "                        [--camera x,y,z] [--param key=value ...] [--seed S] [--out grasps.json]\n"
    "                        [--scene SCENE.yaml [--trial T] [--object FILE] [--label L] [--scene-camera I]]\n\n"
    "Runs one grasp synthesis on the object cloud and prints the best grasp, the per-step\n"
    "timings and the synthesiser's diagnostics.\n\n"
    "  --cloud FILE        the object's points (PCD or PLY; NaNs are dropped by the synthesiser)\n"
    "  --synthesiser NAME  grasp synthesiser plugin (default cshape); see `graspbench plugins`\n"
    "  --gripper FILE      gripper file (default configs/grippers/lacquey_fetch.yaml)\n"
    "  --camera x,y,z      camera position in the cloud's frame [m], when the cloud is not in the\n"
    "                      camera frame: the camera is placed there looking at the cloud's centroid\n"
    "                      (z up), and grasps are reported in the cloud's frame. Default: the cloud\n"
    "                      is in the camera frame (camera at the origin) and so are the grasps.\n"
    "  --param key=value   a synthesiser parameter (repeatable; value in YAML syntax); unknown\n"
    "                      names and out-of-range values are errors\n"
    "  --seed S            experiment seed (default 0): the synthesiser draws from the stream a run\n"
    "                      with this seed gives it (docs/architecture.md)\n"
    "  --scene FILE        the scene the cloud was taken in, sampled like trial T of an experiment:\n"
    "                      its camera --scene-camera I (default 0) gives T_world_camera (the cloud is\n"
    "                      in that camera's optical frame, as `scene render --object-out` writes it)\n"
    "                      and its table the table plane, as the runner's segmenter would. Without a\n"
    "                      plane a synthesiser cannot keep its fingers out of the table (cshape turns\n"
    "                      its table checks off: see `graspbench plugins cshape`)\n"
    "  --trial T           trial index for --scene (default 0)\n"
    "  --object FILE       the scene's replaced target object, as in the experiment entry\n"
    "  --label L           the experiment's scene label, when its entry sets `label:`\n"
    "  --scene-camera I    which scene camera took the cloud (default 0)\n"
    "  --out FILE          write grasps.json (format: docs/grasps_json.md)\n\n"
    "exit: 0 a grasp was found, 1 none (status and reason printed), 2 bad usage/config";

Eigen::Vector3d parse_xyz(const std::string& flag, const std::string& text) {
  std::stringstream ss(text);
  std::string item;
  std::vector<double> v;
  while (std::getline(ss, item, ',')) {
    try {
      std::size_t used = 0;
      v.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw UsageError(flag + " '" + text + "' must be three numbers x,y,z");
    }
  }
  if (v.size() != 3) throw UsageError(flag + " '" + text + "' must be three numbers x,y,z");
  return {v[0], v[1], v[2]};
}

/// Camera optical frame at `position` looking at `target` (+z forward, +x right, +y down, with
/// the cloud frame's +z as up).
Eigen::Isometry3d look_at(const Eigen::Vector3d& position, const Eigen::Vector3d& target) {
  const Eigen::Vector3d forward = (target - position).normalized();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  if (std::abs(forward.dot(up)) > 0.99) up = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d right = forward.cross(up).normalized();
  const Eigen::Vector3d down = forward.cross(right);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = right;
  T.linear().col(1) = down;
  T.linear().col(2) = forward;
  T.translation() = position;
  return T;
}

std::string vec(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(4) << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return s.str();
}

int grasp(const std::vector<std::string>& argv) {
  const Args args(argv, {"--cloud", "--synthesiser", "--gripper", "--camera", "--param", "--seed", "--out", "--scene", "--trial",
                   "--object", "--label", "--scene-camera"}, {});
  if (!args.positional().empty()) throw UsageError("unexpected argument '" + args.positional()[0] + "'");
  if (!args.has("--cloud")) throw UsageError("--cloud is required");
  const std::filesystem::path cloud_file = args.input_path("--cloud");
  const std::string name = args.value("--synthesiser", "cshape");
  const long long seed = args.integer("--seed", 0);
  if (seed < 0) throw UsageError("--seed must be >= 0");

  const std::filesystem::path gripper_file =
      args.has("--gripper") ? args.input_path("--gripper")
                            : resolve_data_path("configs/grippers/lacquey_fetch.yaml", std::filesystem::current_path());
  const GripperModel gripper = load_gripper(gripper_file);

  // Parameters: declared defaults, then --param key=value read strictly against the declaration.
  const Registry registry;
  const PluginInfo& info = registry.info(name);
  if (info.descriptor.kind != PluginKind::grasp_synthesizer)
    throw UsageError("'" + name + "' is a " + to_string(info.descriptor.kind) + " plugin, not a grasp synthesiser");
  YAML::Node params(YAML::NodeType::Map);
  for (const std::string& kv : args.values("--param")) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) throw UsageError("--param '" + kv + "' must be key=value");
    try {
      params[kv.substr(0, eq)] = YAML::Load(kv.substr(eq + 1));
    } catch (const YAML::Exception& e) {
      throw UsageError("--param '" + kv + "': the value is not YAML (" + e.what() + ")");
    }
  }
  const ParamSet param_set = read_params(info.descriptor.params, ConfigMap(params, "<command line>", "param"));
  const Stage<GraspSynthesizer> synthesiser = make_stage<GraspSynthesizer>(registry, name, param_set);
  if (args.has("--scene") && args.has("--camera")) throw UsageError("--scene and --camera exclude each other");
  for (const char* flag : {"--trial", "--object", "--label", "--scene-camera"}) {
    if (args.has(flag) && !args.has("--scene")) throw UsageError(std::string(flag) + " needs --scene");
  }

  // The cloud, in the camera frame as the synthesiser expects.
  const PointCloud cloud_in = read_cloud(cloud_file);
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
  PointCloud cloud_camera = cloud_in;
  if (args.has("--camera")) {
    const Eigen::Vector3d camera = parse_xyz("--camera", args.value("--camera"));
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    std::size_t finite = 0;
    for (const auto& p : cloud_in.points)
      if (p.allFinite()) { centroid += p.cast<double>(); ++finite; }
    if (finite > 0) {
      centroid /= double(finite);
      if ((centroid - camera).norm() < 1e-6) throw UsageError("--camera is at the cloud's centroid");
      T_world_camera = look_at(camera, centroid);
    }
    cloud_camera = transform_cloud(cloud_in, T_world_camera.inverse(), "camera");
  }

  TrialId id;
  id.seed = static_cast<std::uint64_t>(seed);
  Perception perception;
  if (args.has("--scene")) {
    std::optional<std::filesystem::path> object;
    if (args.has("--object")) object = args.input_path("--object");
    const std::filesystem::path scene_path = args.input_path("--scene");
    id.trial = static_cast<int>(args.non_negative("--trial", 0));
    id.scene_label = args.has("--label") ? args.value("--label") : default_scene_label(scene_path, object);
    const Scene scene = sample_scene(SceneFile(scene_path, object), id);
    const long long camera = args.non_negative("--scene-camera", 0);
    if (camera >= static_cast<long long>(scene.cameras.size())) {
      throw UsageError("--scene-camera " + std::to_string(camera) + ": scene '" + scene.name + "' has " +
                       std::to_string(scene.cameras.size()) + " camera(s)");
    }
    T_world_camera = scene.cameras[static_cast<std::size_t>(camera)].T_world_camera;
    perception.frame.intrinsics = scene.cameras[static_cast<std::size_t>(camera)].intrinsics;
    if (const auto plane = table_plane_camera(scene, T_world_camera)) {
      perception.segmentation.has_table_plane = true;
      perception.segmentation.table_plane_camera = *plane;
    }
  }
  perception.frame.T_world_camera = T_world_camera;
  perception.segmentation.object_cloud_camera = std::move(cloud_camera);
  TrialRecord record("grasp", id, name);
  const GraspResult result = synthesise(synthesiser, grasp_request(perception, gripper), id, record);
  if (args.has("--scene")) {
    std::cout << "scene: " << args.value("--scene") << " (label '" << id.scene_label << "', trial " << id.trial
              << "): camera pose " << (perception.segmentation.has_table_plane ? "and table plane" : "(no table)")
              << " from the scene\n";
  }

  std::cout << "cloud: " << cloud_file.string() << " (" << cloud_in.size() << " points, " << cloud_in.count_finite()
            << " finite)\ngripper: " << gripper.name << " (" << gripper_file.string() << ")\nsynthesiser: " << name
            << "\nstatus: " << to_string(result.status);
  if (!result.message.empty()) std::cout << " - " << result.message;
  std::cout << "\n";
  if (!result.grasps.empty()) {
    const Grasp& g = result.grasps.front();
    const char* frame = args.has("--camera") ? "cloud frame" : args.has("--scene") ? "world frame" : "camera frame";
    std::cout << "best grasp (" << result.grasps.size() << " returned; " << frame << "):\n"
              << "  centre_m        " << vec(g.centre_world()) << "\n"
              << "  approach (z_G)  " << vec(g.approach_axis_world()) << "\n"
              << "  closing (y_G)   " << vec(g.closing_axis_world()) << "\n"
              << "  score           " << g.score << "\n"
              << "  opening_width_m " << g.opening_width_m << "\n";
    for (const auto& [k, v] : g.metrics) std::cout << "  " << std::left << std::setw(20) << k << " " << v << "\n";
  }
  std::cout << "step times [ms]:\n";
  for (const auto& [step, s] : result.diagnostics.step_times_s)
    std::cout << "  " << std::left << std::setw(22) << step << std::fixed << std::setprecision(3) << 1e3 * s << "\n";
  std::cout.unsetf(std::ios::floatfield);
  std::cout << std::setprecision(6) << "diagnostics:\n";
  for (const auto& [k, v] : result.diagnostics.values) std::cout << "  " << std::left << std::setw(22) << k << v << "\n";

  if (args.has("--out")) {
    GraspFile file;
    file.synthesizer = name;
    file.gripper_file = gripper_file;
    file.cloud_file = cloud_file;
    file.T_world_camera = T_world_camera;
    file.cloud_points = cloud_in.size();
    file.result = result;
    write_grasp_file(args.value("--out"), file);
    std::cout << "wrote " << args.value("--out") << "\n";
  }
  return result.status == Status::ok && !result.grasps.empty() ? kOk : kTrialsFailed;
}

}  // namespace

GRASPBENCH_COMMAND({"grasp", "synthesise grasps on one cloud file and print the best", kGraspUsage, grasp});

}  // namespace graspbench::cli
