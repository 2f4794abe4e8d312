// graspbench slurm: a sweep as a Slurm job array plus a merge job (graspbench/slurm.hpp).
#include "command.hpp"

#include <graspbench/experiment.hpp>
#include <graspbench/registry.hpp>
#include <graspbench/runner.hpp>
#include <graspbench/slurm.hpp>

#include <iostream>

namespace graspbench::cli {
namespace {

const char* const kSlurmUsage =
    "usage: graspbench slurm EXP.yaml --array N --out DIR [--partition P] [--time T]\n"
    "                        [--cpus-per-task C] [--mem M] [--merge-mem M] [--seed S] [--trials T]\n"
    "                        [--submit]\n\n"
    "Writes DIR/slurm/array.sbatch, a job array of N tasks in which task K runs\n"
    "`graspbench run EXP --shard K/N --jobs $SLURM_CPUS_PER_TASK --resume` into DIR/shards/K (a\n"
    "requeued task resumes its shard), and DIR/slurm/merge.sbatch, which merges the shards into DIR\n"
    "and writes DIR/report.html. DIR must be on a file system every node sees, and so must this\n"
    "graspbench's install prefix, which the scripts call by absolute path (docs/cluster.md).\n\n"
    "  --array N          tasks (shards) in the array\n"
    "  --out DIR          results folder of the whole sweep\n"
    "  --partition P      Slurm partition (default: the cluster's)\n"
    "  --time T           time limit per task, Slurm's format, e.g. 2:00:00\n"
    "  --cpus-per-task C  cores per task, each task's --jobs (default 1)\n"
    "  --mem M            memory per task, Slurm's format, e.g. 4G\n"
    "  --merge-mem M      memory for the merge job, whose HTML report holds every record\n"
    "                     (about 40 KB a record on compare_grasping.yaml; docs/cluster.md)\n"
    "  --seed S, --trials T  passed to every task's run\n"
    "  --submit           submit the array, then the merge job with --dependency=afterok on it,\n"
    "                     with sbatch from PATH, and print both job ids\n\n"
    "exit: 0 written (and submitted), 2 bad usage, an invalid experiment, or sbatch failed";

SlurmOptions slurm_options(const Args& args) {
  SlurmOptions o;
  o.experiment_file = input_path(args.positional()[0]);
  o.out_dir = args.value("--out");
  const long long tasks = args.integer("--array", 0);
  if (tasks < 1 || tasks > 1000000) throw UsageError("--array must be between 1 and 1000000");
  o.array_tasks = static_cast<int>(tasks);
  const long long cpus = args.integer("--cpus-per-task", 1);
  if (cpus < 1 || cpus > 4096) throw UsageError("--cpus-per-task must be between 1 and 4096");
  o.cpus_per_task = static_cast<int>(cpus);
  o.partition = args.value("--partition");
  o.time_limit = args.value("--time");
  o.memory = args.value("--mem");
  o.merge_memory = args.value("--merge-mem");
  if (args.has("--seed")) o.seed = static_cast<std::uint64_t>(args.non_negative("--seed", 0));
  if (args.has("--trials")) {
    const long long trials = args.integer("--trials", 1);
    if (trials < 1) throw UsageError("--trials must be >= 1");
    o.trials = static_cast<int>(trials);
  }
  return o;
}

int slurm(const std::vector<std::string>& argv) {
  const Args args(argv, {"--array", "--out", "--partition", "--time", "--cpus-per-task", "--mem", "--merge-mem", "--seed",
                   "--trials"},
                  {"--submit"});
  if (args.positional().size() != 1) throw UsageError("expected one experiment file");
  if (!args.has("--array")) throw UsageError("--array N is required");
  if (!args.has("--out")) throw UsageError("--out DIR is required");
  SlurmOptions options = slurm_options(args);
  // A task that would fail on its configuration should fail here, before anything is queued.
  const Registry registry;
  const Experiment experiment = load_experiment(options.experiment_file, registry);
  check_experiment(experiment, registry);
  options.job_name = "gb-" + experiment.name;
  const SlurmScripts scripts = write_slurm_scripts(options);
  std::cout << "array script: " << scripts.array_script.string() << "\nmerge script: " << scripts.merge_script.string()
            << "\n";
  if (!args.has("--submit")) {
    std::cout << "submit with: jid=$(sbatch --parsable " << scripts.array_script.string()
              << ") && sbatch --dependency=afterok:$jid " << scripts.merge_script.string() << "\n";
    return kOk;
  }
  const SlurmSubmission jobs = submit_slurm_scripts(scripts);
  std::cout << "array job: " << jobs.array_job_id << "\nmerge job: " << jobs.merge_job_id << "\n";
  return kOk;
}

}  // namespace

GRASPBENCH_COMMAND({"slurm", "write (and submit) a Slurm job array of shards and its merge job", kSlurmUsage, slurm});

}  // namespace graspbench::cli
