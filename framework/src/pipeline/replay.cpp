// graspbench replay: one record of a results folder re-run from what the folder stores, compared
// field by field with what was recorded (graspbench/pipeline.hpp: replay_record).
#include <graspbench/pipeline.hpp>

#include <graspbench/error.hpp>
#include <graspbench/grasp_picture.hpp>
#include <graspbench/results_folder.hpp>

#include <fstream>

namespace graspbench {

namespace fs = std::filesystem;

namespace {

Json find_record(const fs::path& results, const std::string& id) {
  std::ifstream in(results);
  if (!in) throw Error(results.string() + ": cannot be read");
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    Json r = Json::parse(line, nullptr, false);
    if (!r.is_discarded() && r.value("id", "") == id) return r;
  }
  throw Error(results.string() + ": no record with id '" + id + "' (each record's \"id\" field names it)");
}

}  // namespace

std::string record_id(const std::string& scene, int trial, const std::string& synthesizer) {
  std::string id = scene + ".t" + std::to_string(trial) + "." + synthesizer;
  for (char& c : id)
    if (c == '/') c = '+';  // one folder per record under records/
  return id;
}

Json load_run_info(const fs::path& results_dir) {
  const fs::path file = results_dir / "experiment_hash.json";
  std::ifstream in(file);
  if (!in) throw Error(file.string() + ": not found (a folder written by `graspbench run` has one)");
  const Json info = Json::parse(in, nullptr, false);
  if (info.is_discarded() || !info.contains("parts") || !info.contains("experiment_file")) {
    throw Error(file.string() + ": not a graspbench run description");
  }
  return info;
}

ReplayResult replay_record(const fs::path& results_dir, const std::string& id, const Registry& registry,
                           const ReplayOptions& options) {
  const Json info = load_run_info(results_dir);
  ReplayResult result;
  result.stored = find_record(results_dir / "results.jsonl", id);
  const fs::path experiment_file = info["experiment_file"].get<std::string>();
  const std::uint64_t seed = result.stored.value("seed", std::uint64_t{0});
  const Experiment e = load_unchanged_experiment(info, seed, registry, "the record cannot be replayed");

  TrialId trial;
  trial.seed = seed;
  trial.scene_label = result.stored.value("scene", "-");
  trial.trial = result.stored.value("trial", 0);
  const std::string synthesizer = result.stored.value("synthesizer", "-");
  const SceneEntry* entry = nullptr;
  for (const auto& s : e.scenes)
    if (s.label == trial.scene_label) entry = &s;
  if (!e.scenes.empty() && !entry) throw Error("scene '" + trial.scene_label + "' is not in " + experiment_file.string());
  int g = -1;
  for (std::size_t i = 0; i < e.grasp.size(); ++i)
    if (e.grasp[i].label == synthesizer) g = static_cast<int>(i);
  if (!e.grasp.empty() && g < 0) throw Error("synthesiser '" + synthesizer + "' is not in " + experiment_file.string());

  const PipelinePlugins plugins = create_pipeline_plugins(e, registry);
  std::optional<SceneFile> scene_file;
  if (entry) scene_file.emplace(entry->file, entry->object_file);
  TrialRecord record(e.name, trial, "-");
  Perception perception;
  const bool perceived =
      perceive(plugins.sensor, plugins.segmenter, scene_file ? &*scene_file : nullptr, 0, trial, record, &perception);
  record.json()["synthesizer"] = synthesizer;
  if (perceived && g >= 0) {
    SynthesiserOutputs outputs;
    outputs.trace_file = options.trace_file;
    outputs.grasps = &result.grasps;
    run_synthesiser(e, plugins, static_cast<std::size_t>(g), perception, trial, record, outputs);
  }
  result.replayed = record.json();
  result.replayed["id"] = id;
  result.replayed["experiment_hash"] = result.stored.value("experiment_hash", "");
  result.differences = record_differences(result.stored, result.replayed, "recorded", "replayed");

  if (!options.draw_png.empty()) {
    const Eigen::Isometry3d T_camera_world = perception.frame.T_world_camera.inverse();
    std::vector<Grasp> grasps_camera = result.grasps.grasps;
    for (auto& grasp : grasps_camera) grasp.T_world_grasp = T_camera_world * grasp.T_world_grasp;
    const CameraIntrinsics intrinsics = perception.frame.intrinsics.value_or(CameraIntrinsics{});
    GraspPictureOptions picture;
    picture.title = id;
    draw_grasp_picture(perception.segmentation.object_cloud_camera, grasps_camera,
                       g >= 0 ? &*e.grasp[static_cast<std::size_t>(g)].gripper : nullptr, intrinsics, picture,
                       options.draw_png);
  }
  return result;
}

}  // namespace graspbench
