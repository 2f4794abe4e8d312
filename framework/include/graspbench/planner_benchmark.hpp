#pragma once
/// \file planner_benchmark.hpp
/// The paper's planner comparison (section III, Tables III/IV, Figs. 16/17) as a YAML problem:
/// a robot in a scene of boxes, a start and a goal configuration, a list of planners, a number of
/// runs and one or more time limits. Every run is isolated in a worker process, so a planner that
/// crashes (LBTRRT did for the authors) or hangs is recorded as `crash` / `timeout` and the sweep
/// goes on. Outputs: OMPL benchmark logs (ompl_benchmark_statistics.py / Planner Arena), a CSV,
/// a Markdown table shaped like Tables III/IV and box plots. Schema: docs/planning.md.

#include <graspbench/motion_planner.hpp>
#include <graspbench/registry.hpp>

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace graspbench {

/// One planner of the sweep: a planner plugin, and either the value the benchmark file's
/// `planner.entry_param` takes (a name in `planners:`) or parameters of its own.
struct PlannerEntry {
  std::string label;    ///< unique in the problem; the planner name by default
  std::string plugin;   ///< planner plugin (the problem's `planner.plugin` by default)
  std::string planner;  ///< value of `planner.entry_param` (empty: a mapping entry)
  YAML::Node params_yaml;  ///< a mapping entry's own `params` (over the plugin's defaults)
};

struct PlannerBenchmarkProblem {
  std::filesystem::path file;
  std::string name;
  std::string description;
  std::uint64_t seed = 1;
  int runs = 30;                           ///< per planner and time limit (the paper: 30)
  std::vector<double> time_limits_s{3.0};  ///< the paper: 3 s and 10 s
  std::string robot_plugin;               ///< `robot.plugin`: required, no framework default
  YAML::Node robot_params_yaml;            ///< as written (validated into robot_params by load_)
  ParamSet robot_params;
  std::optional<GripperModel> gripper;     ///< mounted on the flange when set
  std::string planner_plugin;              ///< `planner.plugin`, the entries' default: required
  /// `planner.entry_param`: the parameter of planner_plugin that a name in `planners:` sets
  /// (ompl: `planner`); required when any entry is a name.
  std::string planner_entry_param;
  YAML::Node planner_params_yaml;          ///< common parameters of the default plugin's entries
  std::map<std::string, ParamSet> planner_params;  ///< per entry label, validated (load_ only)
  std::vector<PlannerEntry> planners;
  Scene scene;                             ///< table, obstacles (boxes), robot base
  JointVector start;
  JointVector goal;
  double worker_margin_s = 10.0;           ///< a run is killed after time limit × 2 + this [s]
};

/// Parses the file strictly (ConfigError with file, line, key, value); does not look at plugins.
/// The top-level `kind: planner_benchmark` is required.
PlannerBenchmarkProblem read_planner_benchmark_file(const std::filesystem::path& file);
/// read_planner_benchmark_file, then validates the robot and planner parameters against the
/// plugins' declarations (unknown plugin or parameter: ConfigError naming the closest names).
PlannerBenchmarkProblem load_planner_benchmark(const std::filesystem::path& file, const Registry& registry);
/// True when the YAML file's top-level `kind` is `planner_benchmark`.
bool is_planner_benchmark_file(const std::filesystem::path& file);

/// Whether a problem is well posed: start and goal free, the straight joint-space line colliding.
struct ProblemCheck {
  bool start_free = false;
  bool goal_free = false;
  bool straight_line_collides = false;
  double straight_line_colliding_fraction = 0.0;  ///< of the samples along the line
  bool ok() const { return start_free && goal_free && straight_line_collides; }
};
/// `robot` must already hold the problem's scene and gripper (see prepare_robot).
ProblemCheck check_problem(const PlannerBenchmarkProblem& problem, const RobotBackend& robot, double step_rad = 0.01);
/// Sets the problem's scene on the robot and mounts its gripper.
void prepare_robot(const PlannerBenchmarkProblem& problem, RobotBackend& robot);

/// One run of one planner.
struct PlannerRun {
  std::string planner;        ///< entry label
  double time_limit_s = 0.0;
  int run = 0;
  /// exact, approximate, timeout, invalid_start, invalid_goal, crash, error (PlanStatus names);
  /// `crash` / `timeout` also when the worker died or overran.
  std::string status;
  bool solved = false;        ///< exact solution
  double time_s = 0.0;        ///< planning + simplification (the paper's "computing time")
  double planning_time_s = 0.0;
  double simplification_time_s = 0.0;
  double path_length_rad = 0.0;  ///< simplified when simplification ran
  double raw_path_length_rad = 0.0;
  int waypoints = 0;
  double wall_time_s = 0.0;   ///< of the worker, fork to exit
  std::string message;
  /// What the planner reported beside the path (OMPL plugin: diagnostics param:/property:/progress:),
  /// written to the OMPL log: the parameters as used (name → value), run properties under OMPL's
  /// names with their type ("graph states INTEGER" → 412), and progress samples of anytime
  /// planners, each with "time REAL" [s since the solve began].
  std::map<std::string, std::string> parameters;
  std::map<std::string, double> properties;
  std::vector<std::map<std::string, double>> progress;
};

struct PlannerBenchmarkOptions {
  std::optional<int> runs;                 ///< overrides problem.runs
  std::vector<double> time_limits_s;       ///< overrides problem.time_limits_s when not empty
  std::vector<std::string> planners;       ///< only these labels, when not empty (unknown: Error)
  std::filesystem::path out_dir;           ///< default: results/<problem name>
  bool isolate = true;                     ///< one forked worker per run
  bool plots = true;
  /// Progress lines ("[12/690] BiTRRT 3 s run 12: exact 0.014 s, ETA 4 min"); nullptr: silent.
  std::function<void(const std::string&)> progress;
};

struct PlannerBenchmarkSummary {
  std::vector<PlannerRun> runs;
  std::vector<std::filesystem::path> files;  ///< everything written
  double total_time_s = 0.0;
};

PlannerBenchmarkSummary run_planner_benchmark(const PlannerBenchmarkProblem& problem, const Registry& registry,
                                              const PlannerBenchmarkOptions& options);

/// Writers (also used by run_planner_benchmark).
void write_ompl_benchmark_log(const std::filesystem::path& file, const PlannerBenchmarkProblem& problem,
                              double time_limit_s, const std::vector<PlannerRun>& runs, double total_time_s);
void write_planner_runs_csv(const std::filesystem::path& file, const std::vector<PlannerRun>& runs);
/// Tables III/IV: per planner, per time limit: mean (std) time and path length over solved runs,
/// and solved %.
std::string planner_table_markdown(const PlannerBenchmarkProblem& problem, const std::vector<PlannerRun>& runs);

}  // namespace graspbench
