// The stages of one trial (graspbench/pipeline.hpp): what the runner and the CLI both call.
#include <graspbench/pipeline.hpp>

#include <graspbench/cloud_io.hpp>
#include <graspbench/error.hpp>
#include <graspbench/grasp_io.hpp>
#include <graspbench/rng.hpp>

#include <chrono>
#include <cmath>
#include <sstream>

namespace graspbench {

namespace fs = std::filesystem;

namespace {
using Clock = std::chrono::steady_clock;

double elapsed_s(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

/// Creates a stage's plugin; a factory that refuses its parameters is a ConfigError at the stage.
template <class Interface>
Stage<Interface> create_stage(const Experiment& e, const Registry& registry, const StageConfig& config) {
  try {
    return make_stage<Interface>(registry, config.plugin, config.params, config.time_limit_s);
  } catch (const ConfigError&) {
    throw;
  } catch (const Error& error) {
    throw ConfigError(e.file, config.line, config.key_path + ".params", "", error.what());
  }
}
}  // namespace

std::string default_scene_label(const std::filesystem::path& scene_file,
                                const std::optional<std::filesystem::path>& object_file) {
  std::string label = scene_file.stem().string();
  if (object_file) {
    const std::filesystem::path& o = *object_file;
    label += "/" + (o.stem() == "object" ? o.parent_path().filename().string() : o.stem().string());
  }
  return label;
}

std::string stream_identity(const std::string& plugin, const ParamSet& params, const std::vector<ParamSpec>& declared) {
  std::string changed;
  for (const auto& [name, value] : params.values()) {
    const ParamSpec* spec = nullptr;
    for (const auto& s : declared)
      if (s.name == name) spec = &s;
    if (spec && spec->default_value == value) continue;
    changed += (changed.empty() ? "" : ",") + name + "=" + to_string(value);
  }
  return changed.empty() ? plugin : plugin + "{" + changed + "}";
}

Rng stage_rng(const TrialId& id, const std::string& kind, const std::string& identity) {
  // "scene@S", "sensor@S", "grasp:cshape@S", "checker#0:bullet_check@S": perception streams keep
  // the names they always had, so clouds do not change with the synthesisers around them.
  const std::string name = identity.empty() || kind == "sensor" || kind == "segmenter"
                               ? kind + "@" + id.scene_label
                               : kind + ":" + identity + "@" + id.scene_label;
  return make_rng(id.seed, static_cast<std::uint64_t>(id.trial), name);
}

PipelinePlugins create_pipeline_plugins(const Experiment& e, const Registry& registry) {
  PipelinePlugins p;
  p.sensor = create_stage<Sensor>(e, registry, *e.sensor);
  if (e.segmenter) p.segmenter = create_stage<Segmenter>(e, registry, *e.segmenter);
  for (const auto& g : e.grasp) p.grasp.push_back(create_stage<GraspSynthesizer>(e, registry, g));
  if (e.robot) p.robot = create_stage<RobotBackend>(e, registry, *e.robot);
  if (e.planner) p.planner = create_stage<MotionPlanner>(e, registry, *e.planner);
  for (const auto& c : e.checkers) p.checkers.push_back(create_stage<GraspChecker>(e, registry, c));
  return p;
}

// ---- the record encoder ----------------------------------------------------------------------

TrialRecord::TrialRecord(const std::string& experiment, const TrialId& id, const std::string& synthesizer,
                         Listener listener)
    : record_({{"experiment", experiment},
               {"scene", id.scene_label},
               {"trial", id.trial},
               {"synthesizer", synthesizer},
               {"seed", id.seed},
               {"status", "ok"},
               {"stages", Json::object()}}),
      listener_(std::move(listener)) {}

TrialRecord::TrialRecord(Json record, Listener listener)
    : record_(std::move(record)), listener_(std::move(listener)) {}

void TrialRecord::begin(const std::string& stage, double limit_s) {
  if (listener_) listener_(stage, limit_s, record_);
}

bool TrialRecord::end(const std::string& stage, Status status, const std::string& message, double time_s,
                      Json details) {
  details["status"] = to_string(status);
  details["time_s"] = time_s;
  if (!message.empty()) details["message"] = message;
  record_["stages"][stage] = std::move(details);
  if (status == Status::ok) return true;
  if (record_["status"] == "ok") {
    record_["status"] = to_string(status);
    record_["failed_stage"] = stage;
    record_["message"] = message;
  }
  return false;
}

Json grasp_to_json(const Grasp& grasp) {
  Json g = pose_to_json(grasp.T_world_grasp);
  const Eigen::Vector3d a = grasp.approach_axis_world(), c = grasp.closing_axis_world();
  g["approach_axis_world"] = vector_to_json(a);
  g["closing_axis_world"] = vector_to_json(c);
  g["score"] = json_number(grasp.score);
  g["opening_width_m"] = json_number(grasp.opening_width_m);
  g["metrics"] = grasp.metrics;
  return g;
}

Json check_to_json(std::size_t rank, const CheckResult& r) {
  return {{"rank", rank},
          {"status", to_string(r.status)},
          {"outcome", r.status == Status::ok ? to_string(r.outcome) : ""},
          {"slip_m", r.slip_m},
          {"contact_count", r.contact_count},
          {"message", r.message},
          {"diagnostics", diagnostics_to_json(r.diagnostics)}};
}

// ---- the stages ------------------------------------------------------------------------------

namespace {
bool sample_scene(const SceneFile& file, double limit_s, const TrialId& id, TrialRecord& record, Perception* out) {
  // Sampling a scene is part of producing the sensor's input, so it shares the sensor's limit.
  record.begin("scene", limit_s);
  Rng rng = stage_rng(id, "scene", "");
  const auto start = Clock::now();
  try {
    out->scene = file.sample(rng);
  } catch (const std::exception& ex) {
    return record.end("scene", Status::error, ex.what(), elapsed_s(start), Json::object());
  }
  return record.end("scene", Status::ok, "", elapsed_s(start), Json::object());
}
}  // namespace

bool perceive(const Stage<Sensor>& sensor, const Stage<Segmenter>& segmenter, const SceneFile* scene_file,
              int camera_index, const TrialId& id, TrialRecord& record, Perception* out) {
  if (scene_file && !sample_scene(*scene_file, sensor.time_limit_s, id, record, out)) return false;

  record.begin("sensor", sensor.time_limit_s);
  SensorRequest request;
  request.scene = out->scene ? &*out->scene : nullptr;
  request.camera_index = camera_index;
  Rng sensor_rng = stage_rng(id, "sensor", sensor.identity);
  auto start = Clock::now();
  out->frame = guarded_call<SensorFrame>([&] { return sensor.plugin->capture(request, sensor_rng); });
  const Json sensor_details = {{"points", out->frame.cloud_camera.count_finite()},
                               {"diagnostics", diagnostics_to_json(out->frame.diagnostics)}};
  if (!record.end("sensor", out->frame.status, out->frame.message, elapsed_s(start), sensor_details)) return false;
  record.json()["cloud_points"] = out->frame.cloud_camera.count_finite();

  if (!segmenter) {
    out->segmentation.object_cloud_camera = out->frame.cloud_camera;
    record.json()["object_points"] = out->frame.cloud_camera.count_finite();
    return true;
  }
  record.begin("segmenter", segmenter.time_limit_s);
  Rng segmenter_rng = stage_rng(id, "segmenter", segmenter.identity);
  start = Clock::now();
  out->segmentation =
      guarded_call<Segmentation>([&] { return segmenter.plugin->segment(out->frame, segmenter_rng); });
  const Json details = {{"points", out->segmentation.object_cloud_camera.size()},
                        {"clusters", out->segmentation.cluster_count},
                        {"has_table_plane", out->segmentation.has_table_plane},
                        {"diagnostics", diagnostics_to_json(out->segmentation.diagnostics)}};
  const bool ok =
      record.end("segmenter", out->segmentation.status, out->segmentation.message, elapsed_s(start), details);
  record.json()["object_points"] = out->segmentation.object_cloud_camera.size();
  return ok;
}

Scene sample_scene(const SceneFile& file, const TrialId& id) {
  Rng rng = stage_rng(id, "scene", "");
  return file.sample(rng);
}

std::optional<Eigen::Vector4d> table_plane_camera(const Scene& scene, const Eigen::Isometry3d& T_world_camera) {
  if (!scene.table) return std::nullopt;
  const Eigen::Isometry3d T_camera_top = T_world_camera.inverse() * scene.table->T_world_top;
  Eigen::Vector3d n = T_camera_top.linear().col(2);
  const Eigen::Vector3d p = T_camera_top.translation();
  if (n.dot(-p) < 0) n = -n;  // towards the camera at the origin
  return Eigen::Vector4d(n.x(), n.y(), n.z(), -n.dot(p));
}

GraspRequest grasp_request(const Perception& perception, const GripperModel& gripper) {
  GraspRequest request;
  request.object_cloud_camera = &perception.segmentation.object_cloud_camera;
  request.T_world_camera = perception.frame.T_world_camera;
  request.gripper = &gripper;
  if (perception.segmentation.has_table_plane) request.table_plane_camera = perception.segmentation.table_plane_camera;
  if (perception.frame.cloud_camera.organized()) request.organized_cloud_camera = &perception.frame.cloud_camera;
  request.intrinsics = perception.frame.intrinsics;
  return request;
}

std::string grasp_result_problem(const GraspResult& result) {
  if (result.status == Status::ok && result.grasps.empty()) return "status ok with no grasp";
  for (std::size_t i = 0; i < result.grasps.size(); ++i) {
    const Grasp& g = result.grasps[i];
    const std::string at = "grasp " + std::to_string(i) + ": ";
    const Eigen::Matrix3d R = g.T_world_grasp.linear();
    const Eigen::Vector3d p = g.T_world_grasp.translation();
    if (!R.allFinite() || !p.allFinite()) {
      std::ostringstream text;
      text << at << "non-finite pose (position [" << p.transpose() << "], rotation [" << R.row(0) << "; " << R.row(1)
           << "; " << R.row(2) << "])";
      return text.str();
    }
    const double error = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (error > 1e-6 || R.determinant() < 0) {
      std::ostringstream text;
      text << at << "rotation is not orthonormal (max |R^T R - I| = " << error << ", det = " << R.determinant() << ")";
      return text.str();
    }
    if (!std::isfinite(g.opening_width_m) || g.opening_width_m < 0) {
      return at + "opening_width_m = " + std::to_string(g.opening_width_m) + " (must be finite and >= 0)";
    }
    if (!std::isfinite(g.score)) return at + "score = " + std::to_string(g.score) + " (must be finite)";
  }
  return "";
}

GraspResult synthesise(const Stage<GraspSynthesizer>& stage, const GraspRequest& request, const TrialId& id,
                       TrialRecord& record) {
  record.begin("grasp", stage.time_limit_s);
  Rng rng = stage_rng(id, "grasp", stage.identity);
  const auto start = Clock::now();
  GraspResult grasps = guarded_call<GraspResult>([&] { return stage.plugin->synthesize(request, rng); });
  if (grasps.status != Status::error) {
    const std::string problem = grasp_result_problem(grasps);
    if (!problem.empty()) {
      // Never physics-check a pose that is not one: the plugin is at fault, not the grasp.
      grasps.status = Status::error;
      grasps.message = "plugin " + stage.name + " returned an invalid result: " + problem;
      grasps.grasps.clear();
    }
  }
  Json details = {{"grasps", grasps.grasps.size()}, {"diagnostics", diagnostics_to_json(grasps.diagnostics)}};
  if (!grasps.grasps.empty()) details["best"] = grasp_to_json(grasps.grasps.front());
  record.json()["grasp_found"] = !grasps.grasps.empty();
  record.end("grasp", grasps.status, grasps.message, elapsed_s(start), details);
  return grasps;
}

bool execute(const Stage<RobotBackend>& robot, const Stage<MotionPlanner>& planner, const GraspExecutionOptions& options,
             const Grasp& grasp, const GripperModel& gripper, const Scene& scene, const TrialId& id,
             TrialRecord& record) {
  const std::string stage = "execution";
  record.begin(stage, planner.time_limit_s);
  Rng rng = stage_rng(id, "execution", planner.identity);
  const auto start = Clock::now();
  try {
    robot.plugin->set_scene(scene);
    robot.plugin->mount_gripper(gripper);
    const GraspExecutionOutcome outcome = execute_grasp(*robot.plugin, *planner.plugin, grasp, options, rng);
    Json details = {{"outcome", to_string(outcome.outcome)},
                    {"ik_solutions", outcome.ik_solutions},
                    {"plan_status", to_string(outcome.plan.status)},
                    {"planning_time_s", outcome.plan.planning_time_s},
                    {"simplification_time_s", outcome.plan.simplification_time_s},
                    {"path_length_rad", outcome.plan.path_length_rad},
                    {"diagnostics", diagnostics_to_json(outcome.diagnostics)}};
    record.json()["execution_outcome"] = to_string(outcome.outcome);
    // An unreachable grasp or a failed plan is an outcome of the trial, not a failure of the stage.
    return record.end(stage, Status::ok, "", elapsed_s(start), details) &&
           outcome.outcome == ExecutionOutcome::reached;
  } catch (const std::exception& ex) {
    return record.end(stage, Status::error, std::string("plugin threw: ") + ex.what(), elapsed_s(start),
                      Json::object());
  }
}

CheckResult check_grasp(const Stage<GraspChecker>& checker, const Scene& scene, int object_index, const Grasp& grasp,
                        const GripperModel& gripper, std::size_t rank, const TrialId& id,
                        const std::filesystem::path& trace_file) {
  CheckRequest request;
  request.scene = &scene;
  request.object_index = object_index;
  request.grasp = &grasp;
  request.gripper = &gripper;
  request.trace_file = trace_file;
  // One stream per rank: re-checking grasp k alone (graspbench check, replay) draws what the run drew.
  Rng rng = stage_rng(id, "checker#" + std::to_string(rank), checker.identity);
  return guarded_call<CheckResult>([&] { return checker.plugin->check(request, rng); });
}

void check(const Stage<GraspChecker>& checker, const std::string& label, int top_n, bool primary,
           const GraspResult& grasps, const GripperModel& gripper, const Scene& scene, const TrialId& id,
           TrialRecord& record, const std::filesystem::path& best_trace_file) {
  const std::string stage = primary ? "checker" : "checker:" + label;
  record.begin(stage, checker.time_limit_s);
  const auto start = Clock::now();
  Json checks = Json::array();
  Status status = Status::ok;
  std::string message;
  const std::size_t n = std::min<std::size_t>(grasps.grasps.size(), static_cast<std::size_t>(top_n));
  for (std::size_t i = 0; i < n; ++i) {
    const CheckResult r = check_grasp(checker, scene, scene.target_object, grasps.grasps[i], gripper, i, id,
                                      i == 0 ? best_trace_file : std::filesystem::path());
    checks.push_back(check_to_json(i, r));
    if (r.status != Status::ok && status == Status::ok) {
      status = r.status;
      message = r.message;
    }
  }
  Json verdict = {{"plugin", checker.name}, {"checks", checks}};
  if (!checks.empty()) {
    verdict["outcome"] = checks[0]["outcome"];
    verdict["success"] = checks[0]["status"] == "ok" && checks[0]["outcome"] == "success";
    verdict["slip_m"] = checks[0]["slip_m"];
  }
  record.json()["verdicts"][label] = verdict;
  if (primary && !checks.empty()) {
    record.json()["check_outcome"] = verdict["outcome"];
    record.json()["check_success"] = verdict["success"];
  }
  record.end(stage, status, message, elapsed_s(start), {{"checks", checks}});
}

namespace {
void write_artifacts(const fs::path& dir, const Experiment& e, std::size_t g, const Perception& perception,
                     const GraspResult& grasps) {
  fs::create_directories(dir);
  write_cloud(dir / "object.pcd", perception.segmentation.object_cloud_camera);
  GraspFile file;
  file.synthesizer = e.grasp[g].plugin;
  if (e.grasp[g].gripper_file) file.gripper_file = fs::absolute(*e.grasp[g].gripper_file);
  file.cloud_file = "object.pcd";
  file.T_world_camera = perception.frame.T_world_camera;
  file.cloud_points = perception.segmentation.object_cloud_camera.size();
  file.result = grasps;
  write_grasp_file(dir / "grasps.json", file);
}
}  // namespace

void run_synthesiser(const Experiment& e, const PipelinePlugins& plugins, std::size_t g, const Perception& perception,
                     const TrialId& id, TrialRecord& record, const SynthesiserOutputs& outputs) {
  const GripperModel& gripper = *e.grasp[g].gripper;
  const GraspResult grasps = synthesise(plugins.grasp[g], grasp_request(perception, gripper), id, record);
  if (outputs.grasps) *outputs.grasps = grasps;
  if (!outputs.artifacts_dir.empty()) write_artifacts(outputs.artifacts_dir, e, g, perception, grasps);
  if (grasps.status != Status::ok || grasps.grasps.empty() || !perception.scene) return;
  fs::path trace_file = outputs.trace_file;
  if (trace_file.empty() && !outputs.artifacts_dir.empty()) trace_file = outputs.artifacts_dir / "trace.jsonl";
  if (plugins.robot) {
    GraspExecutionOptions options;
    options.pregrasp_offset_m = e.pregrasp_offset_m;
    options.time_limit_s = e.plan_time_limit_s;
    if (!execute(plugins.robot, plugins.planner, options, grasps.grasps.front(), gripper, *perception.scene, id,
                 record))
      return;
  }
  for (std::size_t c = 0; c < plugins.checkers.size(); ++c) {
    check(plugins.checkers[c], e.checkers[c].label, e.checkers[c].top_n, c == 0, grasps, gripper, *perception.scene,
          id, record, c == 0 ? trace_file : fs::path());
  }
}

}  // namespace graspbench
