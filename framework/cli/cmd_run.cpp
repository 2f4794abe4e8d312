// graspbench run / validate
#include "command.hpp"

#include <graspbench/experiment.hpp>
#include <graspbench/planner_benchmark.hpp>
#include <graspbench/runner.hpp>
#include <graspbench/scene.hpp>

#include <iostream>

namespace graspbench::cli {
namespace {

const char* const kRunUsage =
    "usage: graspbench run EXP.yaml [--out DIR] [--resume | --overwrite] [--trials N] [--seed S]\n"
    "                      [--jobs N] [--shard K/N] [--no-isolation] [--quiet]\n\n"
    "Runs the experiment: every scene x trial in a worker process that perceives once, each grasp\n"
    "synthesiser of the trial in a forked child of it (a plugin that crashes or overruns its stage\n"
    "time limit is recorded as crash / timeout). The same seed gives the same records for any --jobs.\n"
    "Writes DIR/results.jsonl (one record per trial x synthesiser, flushed as it goes),\n"
    "DIR/summary.csv and DIR/summary.md. DIR defaults to results/<experiment name>.\n\n"
    "  --out DIR        output folder\n"
    "  --resume         keep DIR/results.jsonl and run only the records it lacks\n"
    "  --overwrite      replace an existing DIR/results.jsonl\n"
    "  --trials N       trials per scene (overrides the file)\n"
    "  --seed S         experiment seed (overrides the file)\n"
    "  --jobs N         trials run at once (default: the number of cores)\n"
    "  --shard K/N      run only part K of N of the trials (1 <= K <= N), e.g. one Slurm array\n"
    "                   task; `graspbench merge` joins the parts' folders (docs/cluster.md)\n"
    "  --no-isolation   run in this process (for a debugger; no crash protection)\n"
    "  --quiet          no progress output\n\n"
    "exit: 0 all records ran, 1 some records failed (error, crash, timeout), 2 bad usage/config";

int run(const std::vector<std::string>& argv) {
  const Args args(argv, {"--out", "--trials", "--seed", "--jobs", "--shard"}, {"--resume", "--overwrite", "--no-isolation", "--quiet"});
  if (args.positional().size() != 1) throw UsageError("expected one experiment file");
  if (args.has("--resume") && args.has("--overwrite")) throw UsageError("--resume and --overwrite exclude each other");
  const Registry registry;
  const Experiment experiment = load_experiment(input_path(args.positional()[0]), registry);
  RunOptions options;
  options.out_dir = args.value("--out");
  options.resume = args.has("--resume");
  options.overwrite = args.has("--overwrite");
  options.isolate = !args.has("--no-isolation");
  options.quiet = args.has("--quiet");
  if (args.has("--trials")) {
    const long long trials = args.integer("--trials", 1);
    if (trials < 1) throw UsageError("--trials must be >= 1");
    options.trials = static_cast<int>(trials);
  }
  if (args.has("--jobs")) {
    const long long jobs = args.integer("--jobs", 1);
    if (jobs < 1) throw UsageError("--jobs must be >= 1");
    options.jobs = static_cast<int>(jobs);
  }
  if (args.has("--shard")) {
    try {
      options.shard = parse_shard(args.value("--shard"));
    } catch (const Error& e) {
      throw UsageError(std::string("--shard: ") + e.what());
    }
  }
  if (args.has("--seed")) options.seed = static_cast<std::uint64_t>(args.non_negative("--seed", 0));
  const RunSummary summary = run_experiment(experiment, registry, options);
  std::cout << "wrote " << summary.records_written << " records";
  if (summary.records_skipped) std::cout << " (" << summary.records_skipped << " already present)";
  std::cout << " to " << summary.results_file.string() << "\nsummary: " << summary.summary_csv.string() << ", "
            << summary.summary_md.string() << "\n";
  if (summary.failed > 0) {
    std::cout << summary.failed << " records failed (status error, crash or timeout)\n";
    return kTrialsFailed;
  }
  return kOk;
}

const char* const kValidateUsage =
    "usage: graspbench validate EXP.yaml\n\n"
    "Parses the experiment strictly, checks every plugin and parameter against its declaration\n"
    "loads every scene and creates every plugin, without running anything. Planner benchmark\n"
    "files (kind: planner_benchmark) are checked too. Exit 0 when valid, 2 otherwise.";

int validate(const std::vector<std::string>& argv) {
  const Args args(argv, {}, {});
  if (args.positional().size() != 1) throw UsageError("expected one experiment file");
  const Registry registry;
  const std::filesystem::path file = input_path(args.positional()[0]);
  if (is_planner_benchmark_file(file)) {
    const PlannerBenchmarkProblem problem = load_planner_benchmark(file, registry);
    std::cout << file.string() << ": valid planner benchmark '" << problem.name << "'\n";
    return kOk;
  }
  const Experiment experiment = load_experiment(file, registry);
  check_experiment(experiment, registry);
  std::cout << args.positional()[0] << ": valid experiment '" << experiment.name << "': "
            << (experiment.scenes.empty() ? 1 : experiment.scenes.size()) << " scene(s) x " << experiment.trials
            << " trial(s) x " << (experiment.grasp.empty() ? 1 : experiment.grasp.size()) << " synthesiser(s)\n";
  return kOk;
}

}  // namespace

GRASPBENCH_COMMAND({"run", "run an experiment YAML and record results", kRunUsage, run});
GRASPBENCH_COMMAND({"validate", "check an experiment YAML without running it", kValidateUsage, validate});

}  // namespace graspbench::cli
