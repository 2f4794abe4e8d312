#pragma once
/// \file pipeline.hpp
/// The stages of one trial as functions — perceive (scene sampling, sensor, segmenter),
/// synthesise, execute, check — and the one record encoder (TrialRecord). `graspbench run` and
/// every CLI command that runs a stage (grasp, check, scene render, replay) call these, so a
/// command reproduces what a run did.
///
/// Random streams: every stage draws from stage_rng(trial, kind, identity), where `trial` is
/// (experiment seed, scene label, trial index), `kind` the stage kind ("scene", "sensor",
/// "segmenter", "grasp", "execution", "checker#<rank>") and `identity` the plugin with its
/// non-default parameters. A record therefore never depends on a stage's label or its position
/// in the experiment's lists (docs/architecture.md).

#include <graspbench/experiment.hpp>
#include <graspbench/grasp_checker.hpp>
#include <graspbench/grasp_execution.hpp>
#include <graspbench/grasp_synthesizer.hpp>
#include <graspbench/robot_backend.hpp>
#include <graspbench/scene.hpp>
#include <graspbench/segmenter.hpp>
#include <graspbench/sensor.hpp>

#include <graspbench/json_io.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace graspbench {

/// What names a trial's random streams.
struct TrialId {
  std::uint64_t seed = 0;         ///< the experiment seed
  std::string scene_label = "-";  ///< the experiment's scene label ("-" without scenes)
  int trial = 0;
};

/// The label an experiment gives a scene entry without `label:`: the scene file's stem, plus
/// "/<object>" when the target is replaced (objects/<name>/object.yaml -> <name>, a mesh -> its stem).
std::string default_scene_label(const std::filesystem::path& scene_file,
                                const std::optional<std::filesystem::path>& object_file);

/// "cshape" for declared defaults, "cshape{mode=all}" with the parameters that differ from them
/// (sorted by name): what a stream is named after, so equal values give equal streams.
std::string stream_identity(const std::string& plugin, const ParamSet& params, const std::vector<ParamSpec>& declared);

/// The stream of stage `kind` of trial `id` for the plugin `identity` (empty for scene sampling).
Rng stage_rng(const TrialId& id, const std::string& kind, const std::string& identity);

/// One plugin object ready to run as a stage.
template <class Interface>
struct Stage {
  std::shared_ptr<Interface> plugin;
  std::string name;          ///< plugin name
  std::string identity;      ///< stream_identity()
  double time_limit_s = 60;  ///< the stage's wall-time limit
  explicit operator bool() const { return plugin != nullptr; }
};

/// Creates a stage from a plugin name and a complete ParamSet (declared defaults filled).
/// Throws ConfigError-free graspbench::Error when the plugin is unknown or of another kind.
template <class Interface>
Stage<Interface> make_stage(const Registry& registry, const std::string& plugin, const ParamSet& params,
                            double time_limit_s = 60.0);

/// The plugin objects of an experiment, created once in the host before any worker forks.
struct PipelinePlugins {
  Stage<Sensor> sensor;
  Stage<Segmenter> segmenter;
  std::vector<Stage<GraspSynthesizer>> grasp;  ///< parallel to Experiment::grasp
  Stage<RobotBackend> robot;
  Stage<MotionPlanner> planner;
  std::vector<Stage<GraspChecker>> checkers;   ///< parallel to Experiment::checkers
};

/// Every stage of the experiment; a factory that refuses its parameters is a ConfigError naming
/// the stage's key and line.
PipelinePlugins create_pipeline_plugins(const Experiment& experiment, const Registry& registry);

/// The record of one trial × synthesiser, built stage by stage: the one place a record's JSON is
/// written (schema in docs/results.md). The listener, when set, hears each stage begin with its
/// time limit and the record so far (the runner forwards it to the host to enforce the limit).
class TrialRecord {
 public:
  using Listener = std::function<void(const std::string& stage, double limit_s, const Json& partial)>;
  TrialRecord(const std::string& experiment, const TrialId& id, const std::string& synthesizer,
              Listener listener = {});
  /// Continues a record built elsewhere (a forked child continues its trial's perception record).
  TrialRecord(Json record, Listener listener);
  void begin(const std::string& stage, double limit_s);
  /// Records a stage; returns false (and marks the record failed) when `status` is not ok.
  bool end(const std::string& stage, Status status, const std::string& message, double time_s, Json details);
  Json& json() { return record_; }
  const Json& json() const { return record_; }

 private:
  Json record_;
  Listener listener_;
};

/// A grasp in the one output encoding (pose as json_io's pose_to_json, axes, score, opening, metrics).
Json grasp_to_json(const Grasp& grasp);
Json check_to_json(std::size_t rank, const CheckResult& result);

/// What the perception stages produced; every synthesiser of a trial is handed the same one.
struct Perception {
  std::optional<Scene> scene;  ///< the sampled world, when there is a scene
  SensorFrame frame;
  Segmentation segmentation;   ///< the whole frame as the object when there is no segmenter
};

/// Scene sampling (when `scene_file` is set), sensor capture, segmentation (when `segmenter` is
/// set). Returns false when a stage did not succeed (the record says which and why).
bool perceive(const Stage<Sensor>& sensor, const Stage<Segmenter>& segmenter, const SceneFile* scene_file,
              int camera_index, const TrialId& id, TrialRecord& record, Perception* out);

/// Samples trial `id` of a scene file (the runner's scene stage, without a record).
Scene sample_scene(const SceneFile& file, const TrialId& id);

/// The scene's table top as a plane in the camera frame (n·p + d = 0, n towards the camera),
/// when the scene has a table: what a segmenter would have found.
std::optional<Eigen::Vector4d> table_plane_camera(const Scene& scene, const Eigen::Isometry3d& T_world_camera);

/// The request a synthesiser gets from a perception result: object cloud, camera pose, table
/// plane (when segmented), the organized sensor frame and its intrinsics.
GraspRequest grasp_request(const Perception& perception, const GripperModel& gripper);

/// What is wrong with a synthesiser's result, or "" when nothing: `ok` with no grasp, a grasp
/// pose that is not finite or whose rotation is not orthonormal (|R^T R - I| > 1e-6, det < 0), a
/// negative or non-finite opening, a non-finite score. Names the grasp's rank and the value.
std::string grasp_result_problem(const GraspResult& result);

/// Runs the synthesiser on `request`; the record gets stages.grasp and grasp_found. A result
/// that fails grasp_result_problem() becomes Status::error naming the plugin and the value.
GraspResult synthesise(const Stage<GraspSynthesizer>& stage, const GraspRequest& request, const TrialId& id,
                       TrialRecord& record);

/// Mounts the gripper, plans and executes the best grasp; false unless it was reached.
bool execute(const Stage<RobotBackend>& robot, const Stage<MotionPlanner>& planner, const GraspExecutionOptions& options,
             const Grasp& grasp, const GripperModel& gripper, const Scene& scene, const TrialId& id,
             TrialRecord& record);

/// One check of the grasp of rank `rank`, drawing from stage_rng(id, "checker#<rank>", identity).
CheckResult check_grasp(const Stage<GraspChecker>& checker, const Scene& scene, int object_index, const Grasp& grasp,
                        const GripperModel& gripper, std::size_t rank, const TrialId& id,
                        const std::filesystem::path& trace_file = {});

/// Checks the best `top_n` grasps with checker `label`; `primary` fills stages.checker,
/// check_outcome and check_success, every checker fills verdicts.<label>.
void check(const Stage<GraspChecker>& checker, const std::string& label, int top_n, bool primary,
           const GraspResult& grasps, const GripperModel& gripper, const Scene& scene, const TrialId& id,
           TrialRecord& record, const std::filesystem::path& best_trace_file = {});

/// What run_synthesiser leaves besides the record.
struct SynthesiserOutputs {
  /// When set (experiment `artifacts: true`): object.pcd (the object cloud, camera frame),
  /// grasps.json (every grasp, docs/grasps_json.md) and trace.jsonl (the primary checker's trace
  /// of the best grasp) are written here (layout: docs/results.md).
  std::filesystem::path artifacts_dir;
  std::filesystem::path trace_file;  ///< when set: the primary checker's trace of the best grasp
  GraspResult* grasps = nullptr;     ///< when set: receives the synthesiser's result
};

/// Synthesis, execution (when the pipeline has a robot) and every check for grasp stage `g`,
/// on a perception result: what one forked child of a trial's worker does.
void run_synthesiser(const Experiment& experiment, const PipelinePlugins& plugins, std::size_t g,
                     const Perception& perception, const TrialId& id, TrialRecord& record,
                     const SynthesiserOutputs& outputs = {});

/// A record's id: "<scene>.t<trial>.<synthesiser>" with '/' as '+' (a folder name).
std::string record_id(const std::string& scene, int trial, const std::string& synthesizer);

/// The run description a results folder keeps (experiment_hash.json: experiment_file, hash,
/// parts). Throws Error when the folder has none.
Json load_run_info(const std::filesystem::path& results_dir);

struct ReplayOptions {
  std::filesystem::path trace_file;  ///< write the primary checker's trace of the best grasp here
  std::filesystem::path draw_png;    ///< draw the object cloud and the grasps here
};

struct ReplayResult {
  Json stored;                           ///< the record as results.jsonl has it
  Json replayed;                         ///< the record re-run now
  std::vector<std::string> differences; ///< "path: recorded X, replayed Y", timings left out
  GraspResult grasps;                    ///< what the synthesiser returned in the replay
};

/// Re-runs record `id` of a results folder from the experiment file and seed the folder names;
/// refuses (Error naming each change) when the experiment no longer matches the run's hash.
ReplayResult replay_record(const std::filesystem::path& results_dir, const std::string& id, const Registry& registry,
                           const ReplayOptions& options);

/// Calls a plugin method; an exception becomes Status::error with its message.
template <class Result, class Call>
Result guarded_call(Call&& call) {
  try {
    return call();
  } catch (const std::exception& e) {
    Result r;
    r.status = Status::error;
    r.message = std::string("plugin threw: ") + e.what();
    return r;
  }
}

}  // namespace graspbench

#include <graspbench/registry.hpp>

namespace graspbench {
template <class Interface>
Stage<Interface> make_stage(const Registry& registry, const std::string& plugin, const ParamSet& params,
                            double time_limit_s) {
  Stage<Interface> stage;
  stage.plugin = registry.create<Interface>(plugin, params);
  stage.name = plugin;
  stage.identity = stream_identity(plugin, params, registry.info(plugin).descriptor.params);
  stage.time_limit_s = time_limit_s;
  return stage;
}
}  // namespace graspbench
