#pragma once
/// \file results_folder.hpp
/// Results folders as a whole (layout: docs/results.md): comparing records with the machine's
/// timings left out, comparing two folders (`graspbench diff`), and merging the folders of a
/// sharded run into the folder one unsharded run would have written (`graspbench merge`).

#include <graspbench/error.hpp>
#include <graspbench/json_io.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace graspbench {

class Registry;
struct Experiment;

/// The experiment file a results folder's run description names (`info`, load_run_info), loaded;
/// an Error "<file> changed since the run, so <purpose>:" listing each changed part when it no
/// longer hashes as recorded with `seed`.
Experiment load_unchanged_experiment(const Json& info, std::uint64_t seed, const Registry& registry,
                                     const std::string& purpose);

/// Fields that measure the machine, not the result (time_s, wall_time_s, *_time_s, ...).
bool is_timing_field(const std::string& key);

/// Where record `b` differs from record `a`, timings left out, one line per field:
/// "path: <name_a> X, <name_b> Y", "path: <name_a>, not <name_b>".
std::vector<std::string> record_differences(const Json& a, const Json& b, const std::string& name_a,
                                            const std::string& name_b);

/// How two results folders differ: experiment hash, records only one holds, and every field of
/// the records both hold (by id), timings and record order aside. Empty when they agree.
std::vector<std::string> compare_results_folders(const std::filesystem::path& a, const std::filesystem::path& b);

/// Thrown when folders given to merge_results come from different experiments (hash, seed,
/// trial count or shard count differ). An experiment file changed since the folders were run is
/// an Error from load_unchanged_experiment.
struct MergeMismatchError : Error {
  using Error::Error;
};

struct MergeOptions {
  std::filesystem::path out_dir;
  bool overwrite = false;  ///< replace results.jsonl already in out_dir (else ResultsExistError)
};

struct MergeSummary {
  int folders = 0;
  int records_expected = 0;            ///< scenes x trials x synthesisers of the experiment
  int records_written = 0;
  std::vector<std::string> missing;     ///< ids of the experiment that no folder holds
  std::vector<std::string> duplicates;  ///< ids held twice with the same content (one kept)
  std::vector<std::string> conflicts;   ///< ids held twice with different content (the first kept)
  std::vector<std::string> unexpected;  ///< ids no trial of the experiment has (dropped)
  std::vector<std::string> shards_absent;  ///< "K/N" parts no folder is
  std::filesystem::path results_file;
  bool complete() const { return missing.empty() && conflicts.empty() && unexpected.empty(); }
};

/// Merges the results folders of one experiment (normally its `--shard K/N` parts) into
/// options.out_dir: results.jsonl in the unsharded run's order (scene, trial, synthesiser),
/// experiment_hash.json and experiment.yaml as the run writes them, records/<id>/ artifacts,
/// the summaries, and merge.json listing what is missing or held twice. The experiment file
/// named by the folders is loaded to know every record it should have.
MergeSummary merge_results(const std::vector<std::filesystem::path>& dirs, const Registry& registry,
                           const MergeOptions& options);

}  // namespace graspbench
