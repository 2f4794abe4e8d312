// graspbench check: physics verdicts for the grasps in a grasps.json (docs/physics_check.md).
// The checker is loaded by name through the registry; the framework names no plugin except as
// the default of --checker.
#include "command.hpp"

#include <graspbench/config.hpp>
#include <graspbench/grasp_checker.hpp>
#include <graspbench/grasp_io.hpp>
#include <graspbench/gripper.hpp>
#include <graspbench/pipeline.hpp>
#include <graspbench/registry.hpp>
#include <graspbench/rng.hpp>
#include <graspbench/safe_io.hpp>
#include <graspbench/scene.hpp>

#include <graspbench/json_io.hpp>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>

namespace graspbench::cli {
namespace {

namespace fs = std::filesystem;
using json = Json;

const char* const kCheckUsage =
    "usage: graspbench check --scene SCENE.yaml --grasps grasps.json [--gripper FILE] [--out verdicts.json]\n"
    "                        [--seed S] [--trial T] [--top N] [--checker NAME] [--params PARAMS.yaml]\n"
    "                        [--object FILE] [--object-index I] [--grasp-frame auto|world|camera]\n"
    "                        [--camera I] [--trace PREFIX] [--label L]\n\n"
    "Runs a physics grasp check (approach, close, lift, shake, hold) on the best N grasps of a\n"
    "grasps.json and prints one verdict per grasp: success, slipped, dropped, approach_collision or\n"
    "no_contact, with the slip and the finger contacts (docs/physics_check.md).\n\n"
    "  --scene FILE     the scene the grasps were computed in; sampled like trial T of an experiment\n"
    "                   with seed S and the experiment's scene label (the file stem, plus /<object>\n"
    "                   with --object; --label L when the experiment sets one), so use the seed and\n"
    "                   trial that produced the grasps\n"
    "  --grasps FILE    grasps.json written by `graspbench grasp` (docs/grasps_json.md)\n"
    "  --gripper FILE   gripper file; default: the gripper_file recorded in grasps.json\n"
    "  --out FILE       write the verdicts as JSON\n"
    "  --seed S         experiment seed (default 0); check of rank i draws from the run's stream\n"
    "                   for that rank (docs/architecture.md), so a run's verdicts are reproduced\n"
    "  --trial T        trial index for the scene sample and the check streams (default 0)\n"
    "  --top N          check the N best grasps (default 1; 0 = all)\n"
    "  --checker NAME   grasp_checker plugin (default bullet_check)\n"
    "  --params FILE    YAML mapping of the checker's parameters (default: declared defaults;\n"
    "                   `graspbench plugins NAME` lists them)\n"
    "  --object FILE    replace the scene's target object (as `graspbench scene render --object`)\n"
    "  --object-index I scene object the grasps are for (default: the scene's target object)\n"
    "  --grasp-frame F  frame of the grasps in the file: world, or camera = the optical frame of\n"
    "                   scene camera --camera I (default 0), as `graspbench grasp` writes for a\n"
    "                   camera-frame cloud (`scene render --object-out`). auto (default): camera\n"
    "                   when the file's T_world_camera is the identity (a camera-frame cloud), else world\n"
    "  --trace PREFIX   write each check's replayable trajectory to PREFIX<i>.jsonl\n"
    "  --label L        the experiment's scene label, when its entry sets `label:`\n\n"
    "Exit 0 when every check ran (whatever the outcomes), 1 when a check could not run, 2 on a\n"
    "usage or configuration error.";

fs::path resolve_gripper(const GraspFile& grasps, const fs::path& grasps_file) {
  throw_unless(!grasps.gripper_file.empty(),
               grasps_file.string() + " records no gripper_file: pass --gripper FILE");
  if (grasps.gripper_file.is_absolute() || fs::exists(grasps.gripper_file)) return grasps.gripper_file;
  return resolve_data_path(grasps.gripper_file, grasps_file.parent_path());
}

int check(const std::vector<std::string>& argv) {
  const Args args(argv,
                  {"--scene", "--grasps", "--gripper", "--out", "--seed", "--trial", "--top", "--checker",
                   "--params", "--object", "--object-index", "--grasp-frame", "--camera", "--trace", "--label"},
                  {});
  if (!args.positional().empty()) throw UsageError("unexpected argument '" + args.positional()[0] + "'");
  if (!args.has("--scene")) throw UsageError("--scene SCENE.yaml is required");
  if (!args.has("--grasps")) throw UsageError("--grasps grasps.json is required");
  const long long seed = args.non_negative("--seed", 0);
  const long long trial = args.non_negative("--trial", 0);
  const long long top = args.integer("--top", 1);
  if (top < 0) throw UsageError("--top must be >= 0 (0 = all)");
  const std::string checker_name = args.value("--checker", "bullet_check");

  const fs::path scene_path = args.input_path("--scene");
  const fs::path grasps_path = args.input_path("--grasps");
  std::optional<fs::path> object_file;
  if (args.has("--object")) object_file = args.input_path("--object");
  const SceneFile scene_file(scene_path, object_file);
  TrialId id;
  id.seed = static_cast<std::uint64_t>(seed);
  id.trial = static_cast<int>(trial);
  id.scene_label = args.has("--label") ? args.value("--label") : default_scene_label(scene_path, object_file);
  Rng scene_rng = stage_rng(id, "scene", "");
  const Scene scene = scene_file.sample(scene_rng);
  const GraspFile grasps = read_grasp_file(grasps_path);
  const fs::path gripper_path = args.has("--gripper") ? args.input_path("--gripper")
                                                      : resolve_gripper(grasps, grasps_path);
  const GripperModel gripper = load_gripper(gripper_path);
  const int object_index = static_cast<int>(args.integer("--object-index", scene.target_object));

  // Grasps into the world frame.
  const std::string frame = args.value("--grasp-frame", "auto");
  if (frame != "auto" && frame != "world" && frame != "camera") throw UsageError("--grasp-frame must be auto, world or camera");
  const bool in_camera = frame == "camera" || (frame == "auto" && grasps.T_world_camera.isApprox(Eigen::Isometry3d::Identity(), 0.0));
  const long long camera = args.non_negative("--camera", 0);
  Eigen::Isometry3d T_world_grasps = Eigen::Isometry3d::Identity();
  if (in_camera) {
    if (camera < 0 || camera >= static_cast<long long>(scene.cameras.size())) {
      throw UsageError("--camera " + std::to_string(camera) + ": scene '" + scene.name + "' has " +
                       std::to_string(scene.cameras.size()) + " camera(s)");
    }
    T_world_grasps = scene.cameras[static_cast<std::size_t>(camera)].T_world_camera;
  }
  std::vector<Grasp> grasps_world = grasps.result.grasps;
  for (auto& g : grasps_world) g.T_world_grasp = T_world_grasps * g.T_world_grasp;

  const Registry registry;
  const PluginInfo& info = registry.info(checker_name);
  if (info.descriptor.kind != PluginKind::grasp_checker) {
    throw UsageError("plugin '" + checker_name + "' is a " + to_string(info.descriptor.kind) +
                     ", not a grasp_checker");
  }
  ParamSet params = default_params(info.descriptor.params);
  if (args.has("--params")) {
    const fs::path params_file = args.input_path("--params");
    params = read_params(info.descriptor.params, ConfigMap(load_yaml_file(params_file), params_file, "params"));
  }
  const Stage<GraspChecker> checker = make_stage<GraspChecker>(registry, checker_name, params);

  const std::size_t available = grasps_world.size();
  const std::size_t n = top == 0 ? available : std::min<std::size_t>(available, static_cast<std::size_t>(top));
  std::cout << "checking " << n << " of " << available << " grasps from " << grasps_path.string() << " ("
            << (grasps.synthesizer.empty() ? "?" : grasps.synthesizer) << ") with " << checker_name << " on '"
            << scene.name << "', gripper " << gripper.name << "\n  grasps taken in the "
            << (in_camera ? "optical frame of camera '" + scene.cameras[static_cast<std::size_t>(camera)].name + "'"
                          : std::string("world frame"))
            << (frame == "auto" ? " (--grasp-frame auto)" : "") << "\n";
  if (available == 0) {
    std::cout << "  no grasps in the file (status " << to_string(grasps.result.status) << ")\n";
  }

  json verdicts = json::array();
  bool all_ran = true;
  std::map<std::string, int> tally;
  for (std::size_t i = 0; i < n; ++i) {
    const Grasp& grasp = grasps_world[i];
    const fs::path trace_file = args.has("--trace") ? fs::path(args.value("--trace") + std::to_string(i) + ".jsonl") : fs::path();
    const auto start = std::chrono::steady_clock::now();
    const CheckResult r = check_grasp(checker, scene, object_index, grasp, gripper, i, id, trace_file);
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    all_ran = all_ran && r.status == Status::ok;
    char line[256];
    if (r.status == Status::ok) {
      ++tally[to_string(r.outcome)];
      std::snprintf(line, sizeof line, "  #%zu score %.4g: %-18s slip %.1f mm, %d contacts (%.0f ms)", i,
                    grasp.score, to_string(r.outcome), 1e3 * r.slip_m, r.contact_count, 1e3 * wall_s);
      std::cout << line << "\n";
    } else {
      ++tally[std::string("status ") + to_string(r.status)];
      std::cout << "  #" << i << ": " << to_string(r.status) << ": " << r.message << "\n";
    }
    json v = check_to_json(i, r);
    v["score"] = grasp.score;
    v["wall_time_s"] = wall_s;
    if (!trace_file.empty() && r.status == Status::ok) v["trace_file"] = trace_file.string();
    verdicts.push_back(std::move(v));
  }
  if (n > 1) {
    std::cout << "  summary:";
    for (const auto& [k, c] : tally) std::cout << " " << k << " " << c;
    std::cout << "\n";
  }

  if (args.has("--out")) {
    const fs::path out = args.value("--out");
    json doc = {{"format", "graspbench.verdicts"},
                {"version", 1},
                {"scene_file", scene_path.string()},
                {"scene", scene.name},
                {"grasps_file", grasps_path.string()},
                {"synthesizer", grasps.synthesizer},
                {"gripper_file", gripper_path.string()},
                {"gripper", gripper.name},
                {"checker", checker_name},
                {"seed", seed},
                {"trial", trial},
                {"object_index", object_index},
                {"grasp_frame", in_camera ? "camera" : "world"},
                {"verdicts", verdicts}};
    write_file_atomic(out, json_pretty(doc) + "\n");
    std::cout << "wrote " << out.string() << "\n";
  }
  return all_ran ? kOk : kTrialsFailed;
}

}  // namespace

GRASPBENCH_COMMAND({"check", "physics verdicts (success, slipped, dropped, ...) for grasps in a grasps.json",
                    kCheckUsage, check});

}  // namespace graspbench::cli
