#pragma once
/// \file runner.hpp
/// Runs an experiment: each trial in a worker process (perception once), each of its synthesisers
/// in a forked child of that worker, so a plugin that crashes or hangs is recorded (crash /
/// timeout) and the run goes on. Up to `jobs` trials run at once. Results are appended to
/// <out>/results.jsonl, one flushed record per trial × synthesiser, and summarised at the end.

#include <graspbench/error.hpp>
#include <graspbench/experiment.hpp>

#include <filesystem>
#include <optional>
#include <string>

namespace graspbench {

/// One of `count` deterministic parts of an experiment's trials (`run --shard K/N`, 1 <= K <= N).
/// Trial units (scene x trial) are numbered scene-major; unit i belongs to part (i mod N) + 1, so
/// every part gets floor or ceil of T/N trials of every scene, the remainders rotating over the
/// parts: each part's expected cost is 1/N of the run's whatever the scenes cost
/// (docs/cluster.md).
struct Shard {
  int index = 1;  ///< K, 1-based (Slurm's array task id)
  int count = 1;  ///< N
  std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
  /// Whether trial unit `unit_index` (scene-major, 0-based) belongs to this part.
  bool holds(int unit_index) const { return unit_index % count == index - 1; }
};

/// Parses "K/N" (1 <= K <= N); throws Error quoting the text otherwise.
Shard parse_shard(const std::string& text);

struct RunOptions {
  std::filesystem::path out_dir;       ///< default: results/<experiment name>
  bool resume = false;                 ///< skip records already in results.jsonl
  bool overwrite = false;              ///< replace an existing results.jsonl (else it is an error)
  std::optional<int> trials;           ///< overrides the experiment's trials
  std::optional<std::uint64_t> seed;   ///< overrides the experiment's seed
  std::optional<int> jobs;             ///< trials run at once (default: default_jobs())
  bool isolate = true;                 ///< run each trial and synthesiser in a forked worker
  bool quiet = false;                  ///< no progress output
  std::optional<Shard> shard;          ///< run only this part of the trials
};

struct RunSummary {
  int records_written = 0;
  int records_skipped = 0;  ///< already present (--resume)
  int failed = 0;           ///< records whose status is error, crash or timeout
  std::filesystem::path results_file;
  std::filesystem::path summary_csv;
  std::filesystem::path summary_md;
};

/// Thrown when the output folder already holds results and neither resume nor overwrite is set.
struct ResultsExistError : Error {
  using Error::Error;
};

/// The number of cores (what `--jobs` defaults to).
int default_jobs();

/// Thrown by --resume when the folder's records came from a different experiment, seed or
/// graspbench version; the message names each part that changed.
struct ResumeMismatchError : Error {
  using Error::Error;
};

/// Everything `run` checks before writing a record: loads each scene and creates each plugin
/// (a plugin that refuses its parameters, e.g. a missing cloud file, is a ConfigError).
void check_experiment(const Experiment& experiment, const Registry& registry);

RunSummary run_experiment(const Experiment& experiment, const Registry& registry,
                          const RunOptions& options);

/// Re-reads results.jsonl and writes summary.csv and summary.md next to it.
void write_summaries(const Experiment& experiment, const std::filesystem::path& out_dir);

}  // namespace graspbench
