// graspbench bench planners: the paper's planner comparison (section III) from a YAML problem.
#include "command.hpp"

#include <graspbench/planner_benchmark.hpp>

#include <cstdlib>
#include <iostream>
#include <sstream>

namespace graspbench::cli {
namespace {

const char* const kBenchPlannersUsage =
    "usage: graspbench bench planners EXP.yaml [--runs N] [--time-limit S ...] [--planners A,B]\n"
    "                                 [--out DIR] [--no-isolation] [--no-plots] [--quiet]\n\n"
    "Runs every planner of the problem (kind: planner_benchmark, see docs/planning.md) N times per\n"
    "time limit, each run in a forked worker: a planner that crashes or hangs is recorded as crash /\n"
    "timeout and the sweep goes on. Writes to DIR (default results/<name>):\n"
    "  ompl/<name>_<S>s.log   OMPL benchmark logs (ompl_benchmark_statistics.py, Planner Arena)\n"
    "  runs.csv               one row per run\n"
    "  table.md               mean (std) time and path length, solved % (the paper's Tables III/IV)\n"
    "  boxplot_{time,length}_<S>s.{png,svg}   box plots (the paper's Figs. 16/17)\n\n"
    "  --runs N          runs per planner and time limit (overrides the file; the paper: 30)\n"
    "  --time-limit S..  one or more time limits in seconds (repeat the flag, list values after it,\n"
    "                    or separate with commas: --time-limit 3 10); overrides the file\n"
    "  --planners A,B    only these planners (labels of the file's `planners`)\n"
    "  --out DIR         output folder\n"
    "  --no-isolation    run in this process (for a debugger; a crash ends the sweep)\n"
    "  --no-plots        skip the box plots\n"
    "  --quiet           no progress output\n\n"
    "exit: 0 every run ended (solved or not), 1 some runs crashed or errored, 2 bad usage/config";

bool parse_seconds(const std::string& text, double* value) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0') return false;
  *value = v;
  return true;
}

int bench_planners(const std::vector<std::string>& argv_in) {
  // --time-limit takes one or more values: pull them out before the strict parse.
  std::vector<std::string> argv;
  std::vector<double> limits;
  for (std::size_t i = 0; i < argv_in.size(); ++i) {
    std::string a = argv_in[i];
    std::string inline_value;
    if (a.rfind("--time-limit=", 0) == 0) {
      inline_value = a.substr(13);
      a = "--time-limit";
    }
    if (a != "--time-limit") {
      argv.push_back(argv_in[i]);
      continue;
    }
    std::vector<std::string> values;
    if (!inline_value.empty()) values.push_back(inline_value);
    while (i + 1 < argv_in.size() && argv_in[i + 1].rfind("--", 0) != 0) {
      double probe = 0;
      std::string next = argv_in[i + 1];
      const std::string first = next.substr(0, next.find(','));
      if (!parse_seconds(first, &probe)) break;  // a positional (the YAML file)
      values.push_back(next);
      ++i;
    }
    if (values.empty()) throw UsageError("--time-limit needs a value");
    for (const auto& v : values) {
      std::stringstream list(v);
      std::string item;
      while (std::getline(list, item, ',')) {
        double s = 0;
        if (!parse_seconds(item, &s) || !(s > 0)) throw UsageError("--time-limit: '" + item + "' is not a positive number");
        limits.push_back(s);
      }
    }
  }
  const Args args(argv, {"--runs", "--planners", "--out"}, {"--no-isolation", "--no-plots", "--quiet"});
  if (args.positional().size() != 1) throw UsageError("expected one planner benchmark file");
  const Registry registry;
  const PlannerBenchmarkProblem problem = load_planner_benchmark(input_path(args.positional()[0]), registry);
  PlannerBenchmarkOptions options;
  if (args.has("--runs")) {
    const long long runs = args.integer("--runs", 30);
    if (runs < 1) throw UsageError("--runs must be >= 1");
    options.runs = static_cast<int>(runs);
  }
  options.time_limits_s = limits;
  if (args.has("--planners")) {
    std::stringstream list(args.value("--planners"));
    std::string item;
    while (std::getline(list, item, ','))
      if (!item.empty()) options.planners.push_back(item);
  }
  options.out_dir = args.value("--out");
  options.isolate = !args.has("--no-isolation");
  options.plots = !args.has("--no-plots");
  if (!args.has("--quiet")) options.progress = [](const std::string& line) { std::cerr << line << "\n"; };

  {  // A trivial or impossible problem is worth a warning before a long sweep.
    auto robot = registry.create<RobotBackend>(problem.robot_plugin, problem.robot_params);
    prepare_robot(problem, *robot);
    const ProblemCheck check = check_problem(problem, *robot);
    if (!check.ok())
      std::cerr << "warning: " << problem.file.string() << ": start " << (check.start_free ? "free" : "IN COLLISION")
                << ", goal " << (check.goal_free ? "free" : "IN COLLISION") << ", straight line "
                << (check.straight_line_collides ? "collides" : "is FREE (trivial problem)") << "\n";
  }
  const PlannerBenchmarkSummary summary = run_planner_benchmark(problem, registry, options);
  int failed = 0;
  for (const auto& r : summary.runs) failed += r.status == "crash" || r.status == "error";
  std::cout << planner_table_markdown(problem, summary.runs) << "\n";
  std::cout << summary.runs.size() << " runs in " << summary.total_time_s << " s; wrote:\n";
  for (const auto& f : summary.files) std::cout << "  " << f.string() << "\n";
  if (failed) {
    std::cout << failed << " runs crashed or errored\n";
    return kTrialsFailed;
  }
  return kOk;
}

GRASPBENCH_COMMAND({"bench planners", "compare motion planners on a planner benchmark (paper Tables III/IV)",
                    kBenchPlannersUsage, bench_planners});

}  // namespace
}  // namespace graspbench::cli
