#pragma once
/// \file slurm.hpp
/// A sweep on a Slurm cluster (docs/cluster.md): a job array whose task K runs
/// `graspbench run EXP --shard K/N` into <out>/shards/K, and a merge job that waits for the whole
/// array (afterok) and merges the shards into <out> as one unsharded run would have written it.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace graspbench {

struct SlurmOptions {
  std::filesystem::path experiment_file;  ///< absolute after write_slurm_scripts
  std::filesystem::path out_dir;          ///< on a file system every node sees
  int array_tasks = 1;                    ///< N: the shards, one per array task
  int cpus_per_task = 1;                  ///< each task runs with --jobs $SLURM_CPUS_PER_TASK
  std::string partition;                  ///< empty: the cluster's default
  std::string time_limit;                 ///< per task, Slurm's format (e.g. 2:00:00); empty: default
  std::string memory;                     ///< per task, Slurm's format (e.g. 4G); empty: default
  std::string merge_memory;               ///< for the merge job (its report holds every record)
  std::optional<std::uint64_t> seed;      ///< passed to every task's run
  std::optional<int> trials;              ///< passed to every task's run
  std::filesystem::path graspbench_exe;   ///< the program the tasks run (this one by default)
  std::string job_name = "graspbench";    ///< the jobs are <job_name>-shards and <job_name>-merge
};

struct SlurmScripts {
  std::filesystem::path array_script;  ///< <out>/slurm/array.sbatch
  std::filesystem::path merge_script;  ///< <out>/slurm/merge.sbatch
};

/// Writes both sbatch scripts (and creates <out>/slurm/logs); throws Error on bad options.
SlurmScripts write_slurm_scripts(SlurmOptions options);

struct SlurmSubmission {
  std::string array_job_id;
  std::string merge_job_id;
};

/// Submits the array, then the merge job depending on it (afterok), with `sbatch --parsable`
/// from PATH in this process's environment. Throws Error quoting sbatch's output on failure.
SlurmSubmission submit_slurm_scripts(const SlurmScripts& scripts);

}  // namespace graspbench
