// graspbench report: the self-contained HTML page of a results folder (report.hpp).
#include <graspbench/config.hpp>
#include <graspbench/error.hpp>
#include <graspbench/experiment.hpp>
#include <graspbench/grasp_checker.hpp>
#include <graspbench/pipeline.hpp>
#include <graspbench/registry.hpp>
#include <graspbench/report.hpp>
#include <graspbench/rng.hpp>
#include <graspbench/safe_io.hpp>
#include <graspbench/scene.hpp>
#include <graspbench/segmenter.hpp>
#include <graspbench/sensor.hpp>

#include "report/html_assets.hpp"
#include "report/results_model.hpp"
#include "report/svg_plot.hpp"
#include "run/runner_internal.hpp"

#include <yaml-cpp/yaml.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

namespace graspbench {

namespace fs = std::filesystem;
using report::format_fixed;
using report::html_escape;
using report::json;

namespace {

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  throw_unless(in.good(), "cannot read " + file.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Text safe inside <script>: no "</" can close the element early.
std::string script_safe(std::string text) {
  for (std::size_t at = text.find("</"); at != std::string::npos; at = text.find("</", at + 3)) text.replace(at, 2, "<\\/");
  return text;
}

std::string three_js_bundle() {
  const fs::path dir = three_js_dir();
  const fs::path core = dir / "three.min.js", orbit = dir / "examples/js/controls/OrbitControls.js";
  throw_unless(fs::exists(core) && fs::exists(orbit),
               "three.js not found in " + dir.string() +
                   " (install Debian's libjs-three, or set GRASPBENCH_THREE_JS_DIR to a folder holding three.min.js "
                   "and examples/js/controls/OrbitControls.js)");
  return "<script>" + script_safe(read_text(core)) + "</script>\n<script>" + script_safe(read_text(orbit)) +
         "</script>\n";
}

std::string page_head(const std::string& title) {
  return std::string("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>") + html_escape(title) +
         "</title>\n<script>" + report::kErrorCaptureJs + "</script>\n<style>" + report::kReportCss + "</style>\n</head>\n";
}

json matrix_json(const Eigen::Isometry3d& T, double resolution = 0) {
  json m = json::array();
  for (int i = 0; i < 16; ++i) {  // column-major, as THREE.Matrix4.fromArray
    const double v = T.matrix().data()[i];
    m.push_back(resolution > 0 ? std::round(v / resolution) * resolution : v);
  }
  return m;
}

/// A pose as results.jsonl stores it: position_m with rotation_matrix (rows) or quaternion_wxyz.
std::optional<Eigen::Isometry3d> pose_from_record(const json& p) {
  if (!p.is_object() || !p.contains("position_m")) return std::nullopt;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const auto& t = p["position_m"];
  T.translation() = Eigen::Vector3d(t[0].get<double>(), t[1].get<double>(), t[2].get<double>());
  if (p.contains("rotation_matrix")) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) T.linear()(r, c) = p["rotation_matrix"][r][c].get<double>();
  } else if (p.contains("quaternion_wxyz")) {
    const auto& q = p["quaternion_wxyz"];
    T.linear() = Eigen::Quaterniond(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(), q[3].get<double>())
                     .normalized()
                     .toRotationMatrix();
  } else {
    return std::nullopt;
  }
  return T;
}

json mesh_json(const Mesh& mesh) {
  json v = json::array(), f = json::array();
  for (const auto& p : mesh.vertices_m)
    for (int i = 0; i < 3; ++i) v.push_back(std::round(p[i] * 1e5) / 1e5);  // 10 µm is plenty to look at
  for (const auto& t : mesh.triangles)
    for (int i = 0; i < 3; ++i) f.push_back(t[i]);
  return {{"vertices", v}, {"triangles", f}};
}

json gripper_json(const GripperModel& g) {
  return {{"name", g.name},
          {"type", g.type == GripperType::parallel_jaw ? "parallel_jaw" : "under_actuated"},
          {"width_m", g.width_m},
          {"finger_thickness_m", g.finger_thickness_m},
          {"proximal_length_m", g.proximal_length_m},
          {"distal_length_m", g.distal_length_m},
          {"max_opening_m", g.max_opening_m},
          {"finger_depth_m", g.finger_depth_m},
          {"palm_size_m", {g.palm_size_m.x(), g.palm_size_m.y(), g.palm_size_m.z()}},
          {"palm_offset_m", g.palm_offset_m}};
}

/// The experiment a results folder was run from: its copy, else (when the copy's relative paths
/// do not resolve from the results folder) the data roots' experiments/<name>.yaml with the same
/// text. Empty when neither loads: the page is then written without 3-D scenes.
std::optional<Experiment> load_run_experiment(const fs::path& results_dir, const Registry& registry,
                                              std::string* problem) {
  const fs::path copy = results_dir / "experiment.yaml";
  if (!fs::exists(copy)) {
    *problem = "no experiment.yaml in " + results_dir.string();
    return std::nullopt;
  }
  try {
    return load_experiment(copy, registry);
  } catch (const std::exception& e) {
    *problem = e.what();
  }
  const std::string text = read_text(copy);
  try {
    const std::string name = YAML::Load(text)["name"].as<std::string>();
    for (const auto& root : data_roots()) {
      const fs::path original = root / "experiments" / (name + ".yaml");
      if (fs::exists(original) && read_text(original) == text) return load_experiment(original, registry);
    }
  } catch (const std::exception& e) {
    *problem += std::string("; ") + e.what();
  }
  return std::nullopt;
}

/// The 3-D scenes of the records: each trial's scene, cloud and physics trace computed again by
/// the pipeline's own stage functions with the run's streams (pipeline.hpp), so they are the
/// run's, or read from the record's artifacts (records/<id>/) when the run saved them.
class SceneViews {
 public:
  SceneViews(const fs::path& results_dir, const HtmlReportOptions& options) : dir_(results_dir), options_(options) {
    std::string problem;
    experiment_ = load_run_experiment(results_dir, registry_, &problem);
    if (!experiment_) std::cerr << "graspbench report: no 3-D scenes: " << problem << "\n";
  }

  /// The viewer entry of a record, or null when its scene cannot be rebuilt.
  json view(const json& record, std::size_t index) {
    if (!experiment_) return nullptr;
    const std::string label = record.value("scene", "");
    const SceneEntry* entry = nullptr;
    for (const auto& s : experiment_->scenes)
      if (s.label == label) entry = &s;
    if (!entry) return nullptr;
    auto& file = scene_files_[label];
    if (!file) file = std::make_shared<SceneFile>(entry->file, entry->object_file);
    const Scene scene = sample_scene(*file, trial_of(record));
    json v = {{"record", index}, {"objects", json::array()}, {"obstacles", json::array()}};
    if (scene.table)
      v["table"] = {{"T", matrix_json(scene.table->T_world_top)},
                    {"size_m", {scene.table->size_m.x(), scene.table->size_m.y(), scene.table->thickness_m}}};
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
      const auto& o = scene.objects[i];
      const std::string key = o.model.source_file + "#" + o.model.name;
      if (!meshes_.contains(key)) meshes_[key] = mesh_json(o.model.mesh_object);
      v["objects"].push_back({{"mesh", key}, {"name", o.model.name}, {"T", matrix_json(o.T_world_object)},
                              {"target", static_cast<int>(i) == scene.target_object}});
    }
    for (const auto& o : scene.obstacles) {
      json ob = {{"name", o.name}, {"T", matrix_json(o.T_world_obstacle)},
                 {"size_m", {o.box_size_m.x(), o.box_size_m.y(), o.box_size_m.z()}}};
      if (o.mesh) {
        const std::string key = "obstacle#" + o.name + "#" + label;
        if (!meshes_.contains(key)) meshes_[key] = mesh_json(*o.mesh);
        ob["mesh"] = key;
      }
      v["obstacles"].push_back(ob);
    }
    add_grasp(record, v);
    add_artifacts(record, v);
    if (!v.contains("cloud") && index < options_.max_cloud_records) add_cloud(record, *file, v);
    if (!v.contains("trace") && index < options_.max_replay_records) add_replayed_trace(record, scene, v);
    return v;
  }

  json meshes() const { return meshes_; }
  json grippers() const { return grippers_; }

 private:
  TrialId trial_of(const json& record) const {
    TrialId id;
    id.seed = record.value("seed", experiment_->seed);
    id.scene_label = record.value("scene", "-");
    id.trial = record.value("trial", 0);
    return id;
  }

  void add_grasp(const json& record, json& v) {
    const json* best = nullptr;
    if (record.contains("stages") && record["stages"].contains("grasp") && record["stages"]["grasp"].contains("best"))
      best = &record["stages"]["grasp"]["best"];
    if (!best) return;
    const auto T = pose_from_record(*best);
    if (!T) return;
    v["grasp"] = {{"T", matrix_json(*T)}, {"opening_width_m", best->value("opening_width_m", 0.0)}};
    const std::string synthesizer = record.value("synthesizer", "");
    for (const auto& stage : experiment_->grasp) {
      if (stage.label != synthesizer || !stage.gripper) continue;
      if (!grippers_.contains(stage.gripper->name)) grippers_[stage.gripper->name] = gripper_json(*stage.gripper);
      v["gripper"] = stage.gripper->name;
    }
  }

  /// The object cloud the synthesiser saw, computed again by the pipeline's perceive() with the
  /// trial's streams. Kept only when its size equals the record's object_points (else the run
  /// differed).
  void add_cloud(const json& record, const SceneFile& file, json& v) {
    if (!experiment_->sensor || !record.contains("object_points")) return;
    try {
      if (!sensor_) {
        sensor_ = make_stage<Sensor>(registry_, experiment_->sensor->plugin, experiment_->sensor->params);
        if (experiment_->segmenter)
          segmenter_ = make_stage<Segmenter>(registry_, experiment_->segmenter->plugin, experiment_->segmenter->params);
      }
      const TrialId id = trial_of(record);
      TrialRecord scratch(experiment_->name, id, "-");
      Perception perception;
      if (!perceive(sensor_, segmenter_, &file, 0, id, scratch, &perception)) return;
      const PointCloud& cloud = perception.segmentation.object_cloud_camera;
      const SensorFrame& frame = perception.frame;
      const std::size_t points = segmenter_ ? cloud.size() : cloud.count_finite();
      if (points != record["object_points"].get<std::size_t>()) {
        std::cerr << "graspbench report: record " << v["record"] << ": the recomputed cloud has " << points
                  << " points, the record " << record["object_points"] << "; no cloud shown\n";
        return;
      }
      json flat = json::array();
      const std::size_t step = std::max<std::size_t>(1, (cloud.size() + options_.max_cloud_points - 1) /
                                                            std::max<std::size_t>(1, options_.max_cloud_points));
      for (std::size_t i = 0; i < cloud.size(); i += step) {
        if (!cloud.points[i].allFinite()) continue;
        const Eigen::Vector3d p = frame.T_world_camera * cloud.points[i].cast<double>();
        for (int k = 0; k < 3; ++k) flat.push_back(std::round(p[k] * 1e4) / 1e4);
      }
      v["cloud"] = flat;
      v["cloud_points"] = points;
    } catch (const std::exception& e) {
      std::cerr << "graspbench report: no cloud for record " << v["record"] << ": " << e.what() << "\n";
    }
  }

  /// The physics trace of the primary check, replayed: the pipeline's check_grasp() of the
  /// experiment's primary checker on the rebuilt scene and the record's best grasp, with the
  /// run's stream for rank 0. The replay's verdict goes with it, so a replay that ends
  /// differently from the run is shown as such.
  void add_replayed_trace(const json& record, const Scene& scene, json& v) {
    if (experiment_->checkers.empty() || !v.contains("grasp") || !record.contains("check_outcome")) return;
    const std::string synthesizer = record.value("synthesizer", "");
    const StageConfig* stage = nullptr;
    for (const auto& g : experiment_->grasp)
      if (g.label == synthesizer && g.gripper) stage = &g;
    const json& best = record["stages"]["grasp"]["best"];
    const auto T = pose_from_record(best);
    if (!stage || !T) return;
    const fs::path file = fs::temp_directory_path() / ("graspbench_report_trace_" + std::to_string(::getpid()) + ".jsonl");
    try {
      if (!checker_)
        checker_ = make_stage<GraspChecker>(registry_, experiment_->checkers.front().plugin,
                                            experiment_->checkers.front().params);
      Grasp grasp;
      grasp.T_world_grasp = *T;
      grasp.opening_width_m = best.value("opening_width_m", 0.0);
      grasp.score = best.value("score", 0.0);
      grasp.synthesizer = stage->plugin;
      grasp.gripper = stage->gripper->name;
      const CheckResult result =
          check_grasp(checker_, scene, scene.target_object, grasp, *stage->gripper, 0, trial_of(record), file);
      if (fs::exists(file)) {
        json trace = read_trace(file);
        if (!trace.is_null()) {
          trace["replayed_outcome"] = to_string(result.outcome);
          v["trace"] = trace;
        }
      }
    } catch (const std::exception& e) {
      std::cerr << "graspbench report: no trace for record " << v["record"] << ": " << e.what() << "\n";
    }
    std::error_code ec;
    fs::remove(file, ec);
  }

  /// Per-record files written with `artifacts: true` (docs/results.md): the physics trace.
  void add_artifacts(const json& record, json& v) {
    fs::path trace = artifact(record, "trace");
    std::error_code ec;
    if (trace.empty() && record.contains("id") && fs::exists(dir_ / "records" / record.value("id", "") / "trace.jsonl", ec))
      trace = dir_ / "records" / record.value("id", "") / "trace.jsonl";
    if (!trace.empty()) v["trace"] = read_trace(trace);
  }

  /// The file of kind `kind` ("trace", "cloud") a record names in its `artifacts`, if it exists.
  fs::path artifact(const json& record, const std::string& kind) const {
    if (!record.contains("artifacts") || !record["artifacts"].is_object()) return {};
    for (const auto& [name, value] : record["artifacts"].items()) {
      if (!value.is_string() || name.find(kind) == std::string::npos) continue;
      const fs::path file = dir_ / value.get<std::string>();
      if (fs::exists(file)) return file;
    }
    return {};
  }

  /// A physics trace (docs/physics_check.md): frames of the object's and the gripper links'
  /// world poses (to 10 µm), subsampled to at most 200 frames for the slider.
  static json read_trace(const fs::path& file) {
    std::ifstream in(file);
    std::string line;
    std::vector<json> frames;
    json header;
    while (std::getline(in, line)) {
      if (line.empty()) continue;
      json j;
      try {
        j = json::parse(line);
      } catch (const json::exception&) {
        continue;
      }
      if (header.is_null()) header = j;
      else frames.push_back(std::move(j));
    }
    if (frames.empty()) return nullptr;
    auto pose = [](const json& p) -> json {
      if (p.contains("p") && p.contains("q"))
        return matrix_json(*pose_from_record({{"position_m", p["p"]}, {"quaternion_wxyz", p["q"]}}), 1e-5);
      const auto T = pose_from_record(p);
      return T ? matrix_json(*T, 1e-5) : json(nullptr);
    };
    const std::size_t step = (frames.size() + 199) / 200;
    json out = {{"links", header.value("links", json::array())}, {"frames", json::array()}};
    for (std::size_t i = 0; i < frames.size(); i += step) {
      const json& f = frames[i];
      json links = json::array();
      for (const auto& l : f.value("links", json::array())) links.push_back(pose(l));
      out["frames"].push_back({{"t", f.value("t", 0.0)}, {"phase", f.value("phase", "")},
                               {"object", f.contains("object") ? pose(f["object"]) : json(nullptr)},
                               {"links", links}});
    }
    return out;
  }

  fs::path dir_;
  HtmlReportOptions options_;
  Registry registry_;
  std::optional<Experiment> experiment_;
  std::map<std::string, std::shared_ptr<SceneFile>> scene_files_;
  Stage<Sensor> sensor_;
  Stage<Segmenter> segmenter_;
  Stage<GraspChecker> checker_;
  json meshes_ = json::object(), grippers_ = json::object();
};

std::string cell(const std::string& column, const std::string& value, bool number = true) {
  return "<td data-col=\"" + html_escape(column) + "\"" + (number ? " class=\"num\"" : "") + ">" + html_escape(value) +
         "</td>";
}

std::string pct(const Proportion& p) { return p.trials ? format_fixed(100 * p.estimate, 1) : ""; }

std::string interval_cell(const std::string& column, const Proportion& p) {
  if (!p.trials) return cell(column, "");
  return "<td data-col=\"" + column + "\" class=\"num\" data-low=\"" + format_fixed(100 * p.low, 1) +
         "\" data-high=\"" + format_fixed(100 * p.high, 1) + "\"><span class=\"value\">" + pct(p) +
         "</span> <span class=\"ci\">[" + format_fixed(100 * p.low, 1) + ", " + format_fixed(100 * p.high, 1) +
         "]</span></td>";
}

std::string headline_html(const report::ResultsModel& m) {
  std::ostringstream s;
  s << "<div class=\"wide\"><table id=\"headline-table\" class=\"data\"><thead><tr><th>synthesiser</th><th>scene</th><th>attempts</th>"
    << "<th>grasp found %</th>";
  if (m.checked) s << "<th>success % [95 % CI]</th><th>held % [95 % CI]</th>";
  for (const auto& o : m.outcomes) s << "<th class=\"outcome\">" << html_escape(o) << "</th>";
  for (const auto& st : m.stages) s << "<th>" << html_escape(st) << " median / p90 [s]</th>";
  s << "</tr></thead><tbody>";
  for (const auto& g : m.headline) {
    const bool overall = g.scene == report::kAllScenes;
    s << "<tr class=\"" << (overall ? "overall" : "per-scene") << "\" data-synthesizer=\"" << html_escape(g.synthesizer)
      << "\" data-scene=\"" << html_escape(g.scene) << "\">" << cell("synthesizer", g.synthesizer, false)
      << cell("scene", g.scene, false) << cell("attempts", std::to_string(g.attempts))
      << cell("grasp_found_pct", pct(g.grasp_found));
    if (m.checked) s << interval_cell("success_pct", g.success) << interval_cell("held_pct", g.held);
    for (const auto& o : m.outcomes) {
      auto it = g.outcomes.find(o);
      s << cell("outcome:" + o, std::to_string(it == g.outcomes.end() ? 0 : it->second));
    }
    for (const auto& st : m.stages) {
      auto it = g.stage_times.find(st);
      s << cell("time:" + st, it == g.stage_times.end() ? ""
                                                        : format_fixed(it->second.median_s, 4) + " / " +
                                                              format_fixed(it->second.p90_s, 4));
    }
    s << "</tr>";
  }
  s << "</tbody></table></div>";
  return s.str();
}

std::string paired_html(const report::ResultsModel& m) {
  if (m.synthesizers.size() < 2 || !m.checked)
    return std::string("<p id=\"paired-none\">") +
           (m.checked ? "One synthesiser: nothing to pair." : "No physics verdicts: nothing to pair.") + "</p>";
  std::ostringstream s;
  s << "<table id=\"paired-table\" class=\"data\"><thead><tr><th>first</th><th>second</th><th>scene</th><th>pairs</th>"
    << "<th>wins</th><th>losses</th><th>ties</th><th>both succeed</th><th>both fail</th><th>McNemar exact p</th>"
    << "</tr></thead><tbody>";
  for (const auto& p : m.pairs) {
    const auto& c = p.comparison;
    s << "<tr data-first=\"" << html_escape(p.first) << "\" data-second=\"" << html_escape(p.second)
      << "\" data-scene=\"" << html_escape(p.scene) << "\">" << cell("first", p.first, false)
      << cell("second", p.second, false) << cell("scene", p.scene, false) << cell("pairs", std::to_string(c.pairs()))
      << cell("wins", std::to_string(c.wins)) << cell("losses", std::to_string(c.losses))
      << cell("ties", std::to_string(c.ties())) << cell("both_success", std::to_string(c.both_success))
      << cell("both_failure", std::to_string(c.both_failure)) << cell("p", report::format_p_value(c.p_value))
      << "</tr>";
  }
  s << "</tbody></table>";
  return s.str();
}

std::string grasp_plots(const report::ResultsModel& m, const std::vector<json>& records) {
  std::ostringstream s;
  std::vector<std::string> rows{report::kAllScenes};
  rows.insert(rows.end(), m.scenes.begin(), m.scenes.end());
  std::vector<report::IntervalPoint> points;
  for (const auto& g : m.headline) {
    const Proportion& p = m.checked ? g.success : g.grasp_found;
    points.push_back({g.scene, g.synthesizer, 100 * p.estimate, 100 * p.low, 100 * p.high,
                      g.synthesizer + " on " + g.scene + ": " + report::format_proportion(p) + " %, n = " +
                          std::to_string(g.attempts)});
  }
  s << "<figure>"
    << report::interval_chart(points, rows, m.synthesizers, 0, 100,
                              m.checked ? "success [% of attempts], bars: Wilson 95 % interval"
                                        : "grasp found [% of attempts], bars: Wilson 95 % interval",
                              m.checked ? "Success per synthesiser and scene" : "Grasp found per synthesiser and scene")
    << "</figure>";
  std::vector<report::StackedBar> bars;
  for (const auto& g : m.headline) {
    report::StackedBar b{g.synthesizer + " · " + g.scene, {}};
    for (const auto& o : m.outcomes) b.parts.push_back(g.outcomes.count(o) ? g.outcomes.at(o) : 0);
    bars.push_back(b);
  }
  s << "<figure>" << report::stacked_share_chart(bars, m.outcomes, "share of attempts [%]", "Outcomes")
    << "</figure>";
  for (const auto& stage : m.stages) {
    std::vector<BoxSeries> series;
    for (const auto& synthesizer : m.synthesizers) {
      BoxSeries b{synthesizer, {}, ""};
      for (const auto& r : records)
        if (r.value("synthesizer", "") == synthesizer && r.contains("stages") && r["stages"].contains(stage) &&
            r["stages"][stage].contains("time_s") && r["stages"][stage]["time_s"].is_number())
          b.values.push_back(r["stages"][stage]["time_s"].get<double>());
      series.push_back(b);
    }
    report::BoxChartOptions o{"Time of stage " + stage + " (all scenes)", stage + " time [s] (log scale)", true, false};
    s << "<figure>" << report::box_chart(series, o) << "</figure>";
  }
  return s.str();
}

std::string select_html(const std::string& id, const std::string& label, const std::vector<std::string>& values) {
  std::ostringstream s;
  s << "<label>" << label << " <select id=\"" << id << "\"><option value=\"\">all</option>";
  for (const auto& v : values) s << "<option>" << html_escape(v) << "</option>";
  s << "</select></label> ";
  return s.str();
}

std::string records_html(const report::ResultsModel& m, const std::vector<json>& records, const json& views) {
  std::ostringstream s;
  s << "<div class=\"filters\">" << select_html("filter-synthesizer", "synthesiser", m.synthesizers)
    << select_html("filter-scene", "scene", m.scenes) << select_html("filter-outcome", "outcome", m.outcomes)
    << "<span id=\"filter-count\"></span></div>";
  s << "<div class=\"scroll\"><table id=\"records-table\" class=\"data\"><thead><tr><th>#</th><th>synthesiser</th>"
    << "<th>scene</th><th>trial</th><th>outcome</th><th>status</th><th>grasps</th><th>score</th>"
    << "<th>wall time [s]</th><th>3-D</th></tr></thead><tbody>";
  for (std::size_t i = 0; i < records.size(); ++i) {
    const json& r = records[i];
    const std::string outcome = report::record_outcome(r);
    std::string grasps, score;
    if (r.contains("stages") && r["stages"].contains("grasp")) {
      const json& g = r["stages"]["grasp"];
      if (g.contains("grasps")) grasps = std::to_string(g["grasps"].get<long long>());
      if (g.contains("best") && g["best"].contains("score") && g["best"]["score"].is_number())
        score = format_fixed(g["best"]["score"].get<double>(), 3);
    }
    const bool viewable = i < views.size() && !views[i].is_null();
    s << "<tr data-record=\"" << i << "\" data-synthesizer=\"" << html_escape(r.value("synthesizer", ""))
      << "\" data-scene=\"" << html_escape(r.value("scene", "")) << "\" data-outcome=\"" << html_escape(outcome)
      << "\">" << cell("index", std::to_string(i)) << cell("synthesizer", r.value("synthesizer", ""), false)
      << cell("scene", r.value("scene", ""), false) << cell("trial", std::to_string(r.value("trial", -1)))
      << "<td data-col=\"outcome\"><span class=\"outcome o-" << html_escape(outcome) << "\">" << html_escape(outcome)
      << "</span></td>" << cell("status", r.value("status", ""), false) << cell("grasps", grasps)
      << cell("score", score)
      << cell("wall_time_s", r.contains("wall_time_s") && r["wall_time_s"].is_number()
                                 ? format_fixed(r["wall_time_s"].get<double>(), 3)
                                 : "")
      << "<td>" << (viewable ? "<button class=\"view\" data-record=\"" + std::to_string(i) + "\">view</button>" : "")
      << "</td></tr>";
  }
  s << "</tbody></table></div>";
  return s.str();
}

fs::path write_grasp_report(const fs::path& results_dir, const HtmlReportOptions& options) {
  const std::vector<json> records = detail::read_results(results_dir / "results.jsonl", false);
  throw_unless(!records.empty(), (results_dir / "results.jsonl").string() + " holds no records");
  const report::ResultsModel model = report::build_model(records);
  SceneViews scenes(results_dir, options);
  json views = json::array();
  for (std::size_t i = 0; i < records.size(); ++i)
    views.push_back(i < options.max_viewer_records ? scenes.view(records[i], i) : json(nullptr));
  const std::string name = records.front().value("experiment", results_dir.filename().string());
  std::string description;
  try {
    const YAML::Node exp = YAML::LoadFile((results_dir / "experiment.yaml").string());
    if (exp["description"]) description = exp["description"].as<std::string>();
  } catch (const std::exception&) {
  }
  json data = {{"kind", "grasp"},
               {"records", json::array()},
               {"views", views},
               {"meshes", scenes.meshes()},
               {"grippers", scenes.grippers()}};
  for (const auto& r : records)
    data["records"].push_back({{"synthesizer", r.value("synthesizer", "")},
                               {"scene", r.value("scene", "")},
                               {"trial", r.value("trial", -1)},
                               {"outcome", report::record_outcome(r)},
                               {"status", r.value("status", "")}});

  std::ostringstream html;
  html << page_head("graspbench report: " + name) << "<body>\n<header><h1>" << html_escape(name) << "</h1>";
  if (!description.empty()) html << "<p class=\"description\">" << html_escape(description) << "</p>";
  html << "<p class=\"meta\">" << records.size() << " records · " << model.synthesizers.size() << " synthesiser(s) · "
       << model.scenes.size() << " scene(s) · from " << html_escape((results_dir / "results.jsonl").string())
       << "</p></header>\n";
  html << "<section id=\"headline\"><h2>Headline</h2><p class=\"explain\">Percentages are of attempts (records). "
       << "Success = the primary checker's verdict <code>success</code>; held = success + slipped; "
       << "[95 % CI] = Wilson score interval; times are median / p90 over records. Column definitions: "
       << "docs/results.md.</p>" << headline_html(model) << "</section>\n";
  html << "<section id=\"paired\"><h2>Paired comparisons</h2><p class=\"explain\">Every two synthesisers on the same "
       << "(scene, trial): wins = the first succeeded and the second did not; p = exact two-sided McNemar test."
       << "</p>" << paired_html(model) << "</section>\n";
  html << "<section id=\"plots\"><h2>Plots</h2>" << grasp_plots(model, records) << "</section>\n";
  html << "<section id=\"records\"><h2>Records</h2>" << records_html(model, records, views) << "</section>\n";
  html << "<section id=\"viewer\"><h2>3-D view</h2><div id=\"viewer-info\">Choose a record (view).</div>"
       << "<div id=\"viewer-wrap\"><canvas id=\"viewer-canvas\" width=\"900\" height=\"560\"></canvas></div>"
       << "<div id=\"trace-controls\" hidden><label>physics check, replayed <input id=\"trace-slider\" type=\"range\" min=\"0\" "
       << "max=\"0\" value=\"0\"></label> <span id=\"trace-time\"></span></div>"
       << "<p class=\"explain\">Orange: the object mesh at its true pose; blue points: the object cloud the synthesiser "
       << "saw (recomputed from the trial's seed and checked against the record's point count); grey: table and obstacles; translucent blue-grey: the gripper at the chosen grasp (palm and fingers "
       << "from its gripper file), axes: approach (blue, z) and closing (green, y). Drag to orbit, wheel to zoom.</p>"
       << "</section>\n";
  html << "<script type=\"application/json\" id=\"report-data\">" << script_safe(data.dump()) << "</script>\n";
  html << three_js_bundle() << "<script>" << report::kViewerJs << "</script>\n</body></html>\n";

  const fs::path out_dir = options.out_dir.empty() ? results_dir : options.out_dir;
  fs::create_directories(out_dir);
  const fs::path file = out_dir / "report.html";
  write_file_atomic(file, html.str());  // checked: a full disk is an IoError naming the file
  return file;
}

}  // namespace

fs::path three_js_dir() {
  if (const char* env = std::getenv("GRASPBENCH_THREE_JS_DIR"); env && *env) return env;
  return "/usr/share/javascript/three";
}

fs::path write_planner_report(const fs::path& results_dir, const HtmlReportOptions& options);

fs::path write_html_report(const fs::path& results_dir, const HtmlReportOptions& options) {
  if (fs::exists(results_dir / "results.jsonl")) return write_grasp_report(results_dir, options);
  if (fs::exists(results_dir / "runs.csv")) return write_planner_report(results_dir, options);
  throw Error(results_dir.string() +
              " holds neither results.jsonl (graspbench run) nor runs.csv (graspbench bench planners)");
}

}  // namespace graspbench
