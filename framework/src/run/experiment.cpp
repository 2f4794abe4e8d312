#include <graspbench/config.hpp>
#include <graspbench/experiment.hpp>
#include <graspbench/gripper.hpp>
#include <graspbench/pipeline.hpp>
#include <graspbench/safe_io.hpp>

#include <set>

namespace graspbench {

namespace fs = std::filesystem;

namespace {

bool valid_label(const std::string& text) {
  if (text.empty()) return false;
  for (char c : text) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' || c == '/')) return false;
  }
  return true;
}

/// Reads `{plugin: NAME, label: ..., params: {...}, time_limit_s: ..., gripper: ...}`.
StageConfig parse_stage(const ConfigMap& map, const std::string& role, PluginKind kind, const Registry& registry,
                        double default_time_limit_s, bool takes_gripper) {
  StageConfig stage;
  stage.role = role;
  stage.key_path = map.key_path();
  stage.line = yaml_line(map.yaml());
  stage.plugin = map.get_string("plugin");
  const PluginInfo* info = nullptr;
  try {
    info = &registry.info(stage.plugin, kind);
  } catch (const Error& e) {
    throw map.error("plugin", e.what());
  }
  if (info->descriptor.kind != kind) {
    throw map.error("plugin", std::string("is a ") + to_string(info->descriptor.kind) + " plugin; the " + role +
                                  " stage needs a " + to_string(kind));
  }
  stage.label = map.get_string("label", stage.plugin);
  if (!valid_label(stage.label)) throw map.error("label", "must be letters, digits, _ - . /");
  stage.time_limit_s = map.get_real("time_limit_s", default_time_limit_s, 0.001, 86400.0);
  if (map.has("params")) {
    stage.params = read_params(info->descriptor.params, map.get_map("params"));
  } else {
    stage.params = default_params(info->descriptor.params);
  }
  if (takes_gripper && map.has("gripper")) {
    stage.gripper_file = map.get_path("gripper");
    stage.gripper = load_gripper(*stage.gripper_file);
  }
  map.finish();
  return stage;
}

/// `checker:` is one stage or a list of stages (each judged on the same grasps, labels unique).
std::vector<StageConfig> parse_checkers(const ConfigMap& pipeline, const Registry& registry, double time_limit_s) {
  auto one = [&](const ConfigMap& map) {
    const int top_n = static_cast<int>(map.get_int("top_n", 1, 1, 1000));
    StageConfig stage = parse_stage(map, "checker", PluginKind::grasp_checker, registry, time_limit_s, false);
    stage.top_n = top_n;
    return stage;
  };
  std::vector<StageConfig> checkers;
  if (!pipeline.yaml()["checker"].IsSequence()) {
    checkers.push_back(one(pipeline.get_map("checker")));
    return checkers;
  }
  const YAML::Node list = pipeline.get_sequence("checker");
  if (list.size() == 0) throw pipeline.error("checker", "must list at least one checker (or be left out)");
  std::set<std::string> labels;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string key = pipeline.child_path("checker") + "[" + std::to_string(i) + "]";
    StageConfig c = one(ConfigMap(list[i], pipeline.file(), key));
    if (!labels.insert(c.label).second) {
      throw ConfigError(pipeline.file(), yaml_line(list[i]), key + ".label", c.label,
                        "two checkers share this label; give each a distinct `label:`");
    }
    checkers.push_back(std::move(c));
  }
  return checkers;
}

std::vector<SceneEntry> parse_scenes(const ConfigMap& root) {
  std::vector<SceneEntry> scenes;
  if (!root.has("scenes")) return scenes;
  const YAML::Node list = root.get_sequence("scenes");
  std::set<std::string> labels;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string key = "scenes[" + std::to_string(i) + "]";
    SceneEntry entry;
    if (list[i].IsScalar()) {
      entry.file = resolve_data_path(list[i].as<std::string>(), root.file().parent_path());
      std::error_code ec;
      if (!fs::exists(entry.file, ec)) {
        throw ConfigError(root.file(), yaml_line(list[i]), key, list[i].as<std::string>(),
                          "scene file not found (looked beside the file and in the data roots)");
      }
    } else {
      ConfigMap map(list[i], root.file(), key);
      entry.file = map.get_path("file");
      if (map.has("object")) entry.object_file = map.get_path("object");
      entry.label = map.get_string("label", "");
      map.finish();
    }
    if (entry.label.empty()) entry.label = default_scene_label(entry.file, entry.object_file);
    if (!labels.insert(entry.label).second) {
      throw ConfigError(root.file(), yaml_line(list[i]), key, entry.label,
                        "duplicate scene label; give one entry a distinct `label:`");
    }
    scenes.push_back(std::move(entry));
  }
  return scenes;
}

void parse_reference(const ConfigMap& root, Experiment* experiment) {
  if (!root.has("reference")) return;
  const ConfigMap reference = root.get_map("reference");
  experiment->reference_source = reference.get_string("source", "");
  const ConfigMap values = reference.get_map("values");
  for (const auto& entry : values.yaml()) {
    const std::string scene = entry.first.as<std::string>();
    const ConfigMap figures = values.get_map(scene);
    for (const auto& figure : figures.yaml()) {
      const std::string name = figure.first.as<std::string>();
      experiment->reference[scene][name] = figures.get_real(name);
    }
    figures.finish();
  }
  values.finish();
  reference.finish();
}

}  // namespace

Experiment load_experiment(const fs::path& file, const Registry& registry) {
  const ConfigMap root(load_yaml_file(file), file);
  Experiment e;
  e.file = file;
  if (root.has("kind") && root.get_string("kind") != "grasp_experiment") {
    throw root.error("kind", "this file is not a grasp experiment (for kind: planner_benchmark use "
                             "`graspbench bench planners`)");
  }
  e.name = root.get_string("name");
  if (!is_folder_name(e.name)) {
    throw root.error("name", "must be letters, digits, _ - ., not only dots (it names the output folder)");
  }
  e.description = root.get_string("description", "");
  e.seed = static_cast<std::uint64_t>(root.get_int("seed", 0, 0, std::nullopt));
  e.trials = static_cast<int>(root.get_int("trials", 1, 1, 1000000));
  e.artifacts = root.get_bool("artifacts", false);
  e.scenes = parse_scenes(root);

  double stage_time_limit_s = 60.0;
  if (root.has("limits")) {
    const ConfigMap limits = root.get_map("limits");
    stage_time_limit_s = limits.get_real("stage_time_limit_s", 60.0, 0.001, 86400.0);
    limits.finish();
  }
  std::optional<fs::path> default_gripper;
  if (root.has("gripper")) default_gripper = root.get_path("gripper");

  const ConfigMap pipeline = root.get_map("pipeline");
  auto stage = [&](const std::string& role, PluginKind kind, bool gripper = false) -> std::optional<StageConfig> {
    if (!pipeline.has(role)) return std::nullopt;
    return parse_stage(pipeline.get_map(role), role, kind, registry, stage_time_limit_s, gripper);
  };
  e.sensor = stage("sensor", PluginKind::sensor);
  if (!e.sensor) throw pipeline.error_here("the pipeline needs a `sensor` stage");
  e.segmenter = stage("segmenter", PluginKind::segmenter);
  if (pipeline.has("grasp")) {
    const YAML::Node list = pipeline.get_sequence("grasp");
    if (list.size() == 0) throw pipeline.error("grasp", "must list at least one synthesiser");
    std::set<std::string> labels;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string key = pipeline.child_path("grasp") + "[" + std::to_string(i) + "]";
      StageConfig g = parse_stage(ConfigMap(list[i], file, key), "grasp", PluginKind::grasp_synthesizer, registry,
                                  stage_time_limit_s, true);
      if (!g.gripper && default_gripper) {
        g.gripper_file = default_gripper;
        g.gripper = load_gripper(*default_gripper);
      }
      if (!g.gripper) {
        throw ConfigError(file, yaml_line(list[i]), key, g.plugin,
                          "no gripper: give `gripper:` here or at the top level");
      }
      if (!labels.insert(g.label).second) {
        throw ConfigError(file, yaml_line(list[i]), key + ".label", g.label,
                          "two synthesisers share this label; give each a distinct `label:`");
      }
      e.grasp.push_back(std::move(g));
    }
  }
  e.robot = stage("robot", PluginKind::robot_backend);
  e.planner = stage("planner", PluginKind::motion_planner);
  if (e.robot.has_value() != e.planner.has_value()) {
    throw pipeline.error_here("`robot` and `planner` go together: give both or neither");
  }
  if (pipeline.has("checker")) e.checkers = parse_checkers(pipeline, registry, stage_time_limit_s);
  const bool acts = e.robot || !e.checkers.empty();
  if (acts && e.grasp.empty()) {
    throw pipeline.error_here("robot/planner/checker stages need at least one `grasp` stage");
  }
  if (acts && e.scenes.empty()) {
    throw root.error_here("robot/planner/checker stages need `scenes:` (the world to act in)");
  }
  pipeline.finish();

  if (root.has("execution")) {
    const ConfigMap execution = root.get_map("execution");
    e.pregrasp_offset_m = execution.get_real("pregrasp_offset_m", 0.10, 0.0, 1.0);
    e.plan_time_limit_s = execution.get_real("plan_time_limit_s", 3.0, 0.001, 3600.0);
    execution.finish();
  }
  parse_reference(root, &e);
  root.finish();
  return e;
}

}  // namespace graspbench
