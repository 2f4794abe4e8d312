#pragma once
// Private pieces of the runner: the work of one trial in its worker, records, progress.

#include <graspbench/pipeline.hpp>
#include <graspbench/runner.hpp>
#include <graspbench/worker.hpp>

#include <chrono>
#include <functional>
#include <optional>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace graspbench::detail {

using json = Json;

/// One unit of work: trial `trial` of scene `scene` (may be null), running the grasp stages
/// `grasp_indices` (empty when the experiment has none; on --resume only the missing ones).
struct TrialUnit {
  const SceneEntry* scene = nullptr;
  const SceneFile* scene_file = nullptr;
  int trial = 0;
  std::vector<int> grasp_indices;
};

std::string unit_scene_label(const TrialUnit& unit);
TrialId trial_id(const TrialUnit& unit, std::uint64_t seed);
/// The synthesiser label of grasp stage `g` ("-" for -1).
std::string synthesizer_label(const Experiment& experiment, int g);
/// (scene, trial, synthesiser): what --resume matches on.
std::string record_key(const std::string& scene, int trial, const std::string& synthesizer);
std::string record_key(const json& record);

/// How much later than a synthesiser child's own limit the host kills the whole trial worker:
/// the worker enforces the child's limit itself and reports the timeout.
constexpr double kChildLimitSlack_s = 5.0;

/// The worker of one trial: perception once, then each grasp stage in its own forked child
/// (crash isolation), sending "stage" messages before each stage and one "record" per
/// synthesiser. Messages carry "synthesizer" when they come from a child.
/// `artifacts_root`, when set, receives records/<id>/ per record (experiment `artifacts: true`).
void run_trial(const Experiment& experiment, std::uint64_t seed, const PipelinePlugins& plugins, const TrialUnit& unit,
               bool isolate, const std::filesystem::path& artifacts_root, WorkerChannel& channel);

/// The record the host writes when a worker died or overran: what it had reported so far,
/// marked with the stage that was running.
json failure_record(const json& partial, const std::string& stage, const std::string& status,
                    const std::string& message);

/// Where a record stands in results.jsonl.
struct ResultLocation {
  int line = 0;                ///< 1-based
  std::uintmax_t offset = 0;   ///< byte offset of the line's start
};
struct ResultsScan {
  std::optional<ResultLocation> torn_last;  ///< a last line that is no record (a crash mid-write)
};
/// Streams the records of results.jsonl to `take` in file order, holding one at a time (folders
/// of 10^6 records). A line that is no record before the last is an Error naming its line
/// number; a bad last line is left out and reported in the result.
ResultsScan for_each_result(const std::filesystem::path& file,
                            const std::function<void(json&&, const ResultLocation&)>& take);

/// Reads results.jsonl; drops a torn last line (a crash mid-write) by cutting the file before it.
/// A corrupt line before the last is an Error naming its line number.
std::vector<json> read_results(const std::filesystem::path& file, bool repair);
/// Refuses to resume into results of another experiment or seed (the records carry both).
void check_resume_matches(const std::filesystem::path& file, const std::vector<json>& records,
                          const std::string& experiment, std::uint64_t seed);

/// Progress on stderr: a bar with ETA on a terminal, plain lines otherwise.
class Progress {
 public:
  Progress(int total, bool quiet);
  void skip(int count);
  void done(const std::string& what);
  void finish();

 private:
  int total_, completed_ = 0, skipped_ = 0;
  bool quiet_, tty_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace graspbench::detail
