#pragma once
/// \file experiment.hpp
/// Experiment YAML (schema in docs/experiments.md), parsed strictly and validated against the
/// plugins' declarations before anything runs.

#include <graspbench/registry.hpp>
#include <graspbench/types.hpp>

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace graspbench {

/// One pipeline stage: which plugin, with which validated parameters.
struct StageConfig {
  std::string role;          ///< "sensor", "segmenter", "grasp", "robot", "planner", "checker"
  std::string plugin;        ///< plugin name
  std::string label;         ///< unique within the experiment; defaults to the plugin name
  ParamSet params;           ///< complete (defaults filled)
  double time_limit_s = 60;  ///< wall-time limit of this stage in one trial
  std::optional<std::filesystem::path> gripper_file;  ///< grasp stages: the gripper used
  std::optional<GripperModel> gripper;
  int top_n = 1;             ///< checker stages: the best N grasps of each synthesiser are checked
  std::string key_path;      ///< where the stage is written, e.g. "pipeline.grasp[1]" (for messages)
  int line = 0;              ///< its line in the experiment file
};

/// A scene to run trials on: a scene file, optionally with its target object replaced.
struct SceneEntry {
  std::filesystem::path file;
  std::optional<std::filesystem::path> object_file;
  std::string label;  ///< unique; "<scene name>" or "<scene name>/<object name>"
};

struct Experiment {
  std::filesystem::path file;
  std::string name;
  std::string description;
  std::uint64_t seed = 0;
  int trials = 1;                  ///< per scene (or in total when there are no scenes)
  std::vector<SceneEntry> scenes;  ///< empty: the sensor needs no scene (e.g. pcd_file)
  std::optional<StageConfig> sensor;
  std::optional<StageConfig> segmenter;
  std::vector<StageConfig> grasp;  ///< run head-to-head on identical inputs
  std::optional<StageConfig> robot;
  std::optional<StageConfig> planner;
  /// Every checker judges the same grasps; the first is the primary one, whose verdict fills the
  /// record's check_outcome / check_success (and the summaries). Labels are unique.
  std::vector<StageConfig> checkers;
  bool artifacts = false;          ///< save object cloud, grasps and check trace per record
  double pregrasp_offset_m = 0.10; ///< grasp execution: back-off along the approach axis
  double plan_time_limit_s = 3.0;  ///< grasp execution: planning time limit
  /// Optional published figures to print beside the results, per scene label:
  /// e.g. reference["drill"]["points"] = 8154.
  std::map<std::string, std::map<std::string, double>> reference;
  std::string reference_source;    ///< where the reference figures come from
};

/// Parses and validates `file`: unknown keys, wrong types, out-of-range values, unknown plugins
/// (with the closest names), undeclared parameters and missing files are ConfigErrors.
Experiment load_experiment(const std::filesystem::path& file, const Registry& registry);

/// What a run's records depend on, part by part: graspbench version and plugin ABI, name, seed,
/// every stage's plugin with its resolved parameters, each gripper and scene by its file contents
/// (scene file, replaced target object and its mesh). Records carry hash(); the results folder
/// keeps the parts (experiment_hash.json), so --resume can name what changed.
struct ExperimentFingerprint {
  std::map<std::string, std::string> parts;  ///< e.g. "pipeline.grasp.cshape" -> "cshape mode=first ..."
  std::string hash() const;                  ///< 16 hex digits (FNV-1a 64 of the parts)
  /// "key: before -> now" for every part that differs from `before`.
  std::vector<std::string> differences(const ExperimentFingerprint& before) const;
};

ExperimentFingerprint fingerprint(const Experiment& experiment, std::uint64_t seed);

/// The graspbench version ("0.1.0"), as `graspbench --version` prints it.
const char* graspbench_version();

/// Parses and validates `file`: unknown keys, wrong types, out-of-range values, unknown plugins
/// (with the closest names), undeclared parameters and missing files are ConfigErrors.
Experiment load_experiment(const std::filesystem::path& file, const Registry& registry);

}  // namespace graspbench
