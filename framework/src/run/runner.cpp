#include "run/runner_internal.hpp"

#include <graspbench/config.hpp>
#include <graspbench/safe_io.hpp>

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <deque>
#include <fstream>
#include <iostream>
#include <optional>
#include <thread>

namespace graspbench {

namespace fs = std::filesystem;
using detail::json;

namespace detail {

std::string unit_scene_label(const TrialUnit& unit) { return unit.scene ? unit.scene->label : "-"; }

TrialId trial_id(const TrialUnit& unit, std::uint64_t seed) {
  TrialId id;
  id.seed = seed;
  id.scene_label = unit_scene_label(unit);
  id.trial = unit.trial;
  return id;
}

std::string synthesizer_label(const Experiment& e, int g) {
  return g >= 0 ? e.grasp[static_cast<std::size_t>(g)].label : "-";
}

std::string record_key(const std::string& scene, int trial, const std::string& synthesizer) {
  return scene + "\x1f" + std::to_string(trial) + "\x1f" + synthesizer;
}

std::string record_key(const json& r) {
  return record_key(r.value("scene", ""), r.value("trial", -1), r.value("synthesizer", ""));
}

namespace {
/// Why a line of results.jsonl is not a record ("" when it is one, parsed into `record`).
std::string parse_result_line(const std::string& text, json* record) {
  try {
    *record = json::parse(text);
    return record->is_object() ? "" : "is not a JSON object";
  } catch (const json::exception& e) {
    return "is not valid JSON (" + std::string(e.what()) + ")";
  }
}
}  // namespace

ResultsScan for_each_result(const fs::path& file, const std::function<void(json&&, const ResultLocation&)>& take) {
  ResultsScan scan;
  std::error_code ec;
  if (!fs::exists(file, ec)) return scan;
  check_input_file(file, "results file", std::uintmax_t(1) << 40);
  std::ifstream in(file, std::ios::binary);
  std::string text, problem;
  ResultLocation bad;
  for (ResultLocation at{1, 0}; std::getline(in, text); ++at.line, at.offset = static_cast<std::uintmax_t>(in.tellg())) {
    if (text.empty()) continue;
    // Only the last line can be torn by a crash mid-write; damage elsewhere is not ours to drop.
    if (!problem.empty()) {
      throw Error(file.string() + ":" + std::to_string(bad.line) + ": record " + problem +
                  "; the file is damaged: repair or delete that line, or start again with --overwrite");
    }
    json record;
    problem = parse_result_line(text, &record);
    if (problem.empty()) {
      take(std::move(record), at);
    } else {
      bad = at;
    }
    if (in.eof()) break;
  }
  if (in.bad()) throw IoError(os_error(file, "reading"));
  if (!problem.empty()) scan.torn_last = bad;
  return scan;
}

std::vector<json> read_results(const fs::path& file, bool repair) {
  std::vector<json> records;
  const ResultsScan scan = for_each_result(file, [&](json&& r, const ResultLocation&) { records.push_back(std::move(r)); });
  if (scan.torn_last && repair) {
    std::error_code ec;
    fs::resize_file(file, scan.torn_last->offset, ec);
    if (ec) throw IoError(file.string() + ": cutting off the torn last record failed: " + ec.message());
    std::cerr << "graspbench: " << file.string() << ":" << scan.torn_last->line
              << ": dropped a torn last record (a run was interrupted while writing it)\n";
  }
  return records;
}

void check_resume_matches(const fs::path& file, const std::vector<json>& records, const std::string& experiment,
                          std::uint64_t seed) {
  for (const auto& r : records) {
    const std::string name = r.value("experiment", experiment);
    if (name != experiment) {
      throw ResumeMismatchError(file.string() + " holds records of experiment '" + name + "', not '" + experiment +
                  "': resume only into a folder of the same experiment (or use another --out)");
    }
    if (r.contains("seed") && !(r["seed"].is_number_unsigned() && r["seed"].get<std::uint64_t>() == seed)) {
      throw ResumeMismatchError(file.string() + " was recorded with seed " + r["seed"].dump() + ", this run uses seed " +
                  std::to_string(seed) + ": resume with the same seed, or use another --out or --overwrite");
    }
  }
}

Progress::Progress(int total, bool quiet)
    : total_(total), quiet_(quiet), tty_(::isatty(STDERR_FILENO) != 0), start_(std::chrono::steady_clock::now()) {}

void Progress::skip(int count) { skipped_ += count; }

void Progress::done(const std::string& what) {
  ++completed_;
  if (quiet_) return;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const int finished = completed_ + skipped_;
  const double eta = completed_ > 0 ? elapsed / completed_ * (total_ - finished) : 0.0;
  char timing[96];
  std::snprintf(timing, sizeof timing, "elapsed %.1f s, ETA %.1f s", elapsed, eta);
  if (tty_) {
    constexpr int kWidth = 30;
    const int filled = total_ > 0 ? kWidth * finished / total_ : kWidth;
    std::cerr << "\r[" << std::string(filled, '#') << std::string(kWidth - filled, '.') << "] " << finished << "/"
              << total_ << "  " << timing << "  " << what.substr(0, 40) << "\x1b[K" << std::flush;
  } else {
    std::cerr << "progress: " << finished << "/" << total_ << " " << what << " (" << timing << ")\n";
  }
}

void Progress::finish() {
  if (!quiet_ && tty_) std::cerr << '\n';
}

json failure_record(const json& partial, const std::string& stage, const std::string& status,
                    const std::string& message) {
  json record = partial;
  record["status"] = status;
  record["failed_stage"] = stage;
  record["message"] = message;
  record["stages"][stage] = {{"status", status}, {"message", message}};
  return record;
}

}  // namespace detail

namespace {

/// The trials to run, in order: those of `shard` (all without one); on --resume only those with a
/// missing record, and in each only the missing synthesisers. The shard is chosen on the whole
/// plan, before --resume filters it, so a requeued part runs the same trials.
std::vector<detail::TrialUnit> plan_trials(const Experiment& e, int trials, const std::vector<SceneFile>& scene_files,
                                           const std::optional<Shard>& shard, const std::set<std::string>& done,
                                           int* skipped) {
  std::vector<detail::TrialUnit> units;
  const int scene_count = e.scenes.empty() ? 1 : static_cast<int>(e.scenes.size());
  for (int s = 0; s < scene_count; ++s) {
    for (int t = 0; t < trials; ++t) {
      if (shard && !shard->holds(s * trials + t)) continue;
      detail::TrialUnit unit;
      if (!e.scenes.empty()) {
        unit.scene = &e.scenes[static_cast<std::size_t>(s)];
        unit.scene_file = &scene_files[static_cast<std::size_t>(s)];
      }
      unit.trial = t;
      const int grasp_count = static_cast<int>(e.grasp.size());
      bool missing = false;
      for (int g = (grasp_count == 0 ? -1 : 0); g < std::max(grasp_count, 0); ++g) {
        if (done.count(detail::record_key(detail::unit_scene_label(unit), t, detail::synthesizer_label(e, g)))) {
          ++*skipped;
          continue;
        }
        missing = true;
        if (g >= 0) unit.grasp_indices.push_back(g);
      }
      if (missing) units.push_back(unit);
    }
  }
  return units;
}

/// The limit before the worker's first stage message (it sends one as soon as it starts, so this
/// only bounds a worker that hangs before running anything).
constexpr double kWorkerStartLimit_s = 120.0;

/// One trial's worker as the host sees it: the stage running, the record so far, and which
/// synthesisers still owe a record (written as failures if the worker dies or overruns).
struct ActiveTrial {
  const detail::TrialUnit* unit = nullptr;
  std::set<std::string> owed;
  std::string stage = "start";
  double stage_limit_s = 0;
  json partial;                      // perception so far (no synthesiser)
  std::string child;                 // synthesiser running in a child, if any
  json child_partial;
  std::vector<json> records;         // arrived, not yet written
  std::unique_ptr<WorkerProcess> process;
};

bool is_failure(const json& record) {
  const std::string status = record.value("status", "");
  return status == "error" || status == "crash" || status == "timeout";
}

void make_output_folder(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IoError(dir.string() + ": creating the output folder failed: " + ec.message());
  if (!fs::is_directory(dir, ec)) throw Error(dir.string() + ": the output path exists and is not a folder");
}

void prepare_output(const fs::path& results, const RunOptions& options) {
  std::error_code ec;
  if (fs::exists(results, ec) && !options.resume) {
    if (!options.overwrite) {
      throw ResultsExistError(results.string() +
                              " already exists: pass --resume to continue it, or --overwrite to start again");
    }
    fs::remove(results);
  }
}

/// Runs the trials in up to `jobs` workers at once and hands every record to `write` as it
/// arrives (from the host's single thread: records are written whole, one line each).
class TrialScheduler {
 public:
  TrialScheduler(const Experiment& e, std::uint64_t seed, const PipelinePlugins& plugins, bool isolate,
                 fs::path artifacts_root, std::function<void(const json&)> write)
      : e_(e), seed_(seed), plugins_(plugins), isolate_(isolate), artifacts_root_(std::move(artifacts_root)),
        write_(std::move(write)) {}

  void run(const std::vector<detail::TrialUnit>& units, int jobs) {
    if (!isolate_) {
      for (const auto& unit : units) run_in_process(unit);
      return;
    }
    std::deque<const detail::TrialUnit*> pending;
    for (const auto& u : units) pending.push_back(&u);
    std::vector<std::unique_ptr<ActiveTrial>> active;
    while (!pending.empty() || !active.empty()) {
      while (!pending.empty() && static_cast<int>(active.size()) < jobs) {
        active.push_back(start(*pending.front()));
        pending.pop_front();
      }
      wait_and_read(active);
    }
  }

 private:
  std::unique_ptr<ActiveTrial> start(const detail::TrialUnit& unit) {
    auto t = std::make_unique<ActiveTrial>();
    t->unit = &unit;
    t->stage_limit_s = kWorkerStartLimit_s;
    const TrialId id = detail::trial_id(unit, seed_);
    t->partial = TrialRecord(e_.name, id, "-").json();
    for (int g : unit.grasp_indices) t->owed.insert(detail::synthesizer_label(e_, g));
    if (unit.grasp_indices.empty()) t->owed.insert("-");
    ActiveTrial* raw = t.get();
    t->process = std::make_unique<WorkerProcess>(
        [this, &unit](WorkerChannel& channel) { detail::run_trial(e_, seed_, plugins_, unit, true, artifacts_root_, channel); },
        kWorkerStartLimit_s, [this, raw](const std::string& line) { return on_message(*raw, line); });
    return t;
  }

  std::optional<double> on_message(ActiveTrial& t, const std::string& line) {
    json m;
    try {
      m = json::parse(line);
    } catch (const json::exception&) {
      return std::nullopt;
    }
    const std::string type = m.value("type", "");
    if (type == "stage") {
      t.stage = m.value("stage", "?");
      t.stage_limit_s = m.value("limit_s", 60.0);
      if (m.contains("synthesizer")) {
        t.child = m["synthesizer"].get<std::string>();
        t.child_partial = m["partial"];
      } else {
        t.partial = m["partial"];
      }
      return t.stage_limit_s;
    }
    if (type == "record") {
      const json& r = m["record"];
      t.owed.erase(r.value("synthesizer", "-"));
      t.child.clear();
      write_(r);
    }
    return std::nullopt;
  }

  void wait_and_read(std::vector<std::unique_ptr<ActiveTrial>>& active) {
    std::vector<pollfd> fds;
    auto earliest = active.front()->process->deadline();
    for (const auto& t : active) {
      fds.push_back({t->process->fd(), POLLIN, 0});
      earliest = std::min(earliest, t->process->deadline());
    }
    const double wait_ms = std::chrono::duration<double, std::milli>(earliest - WorkerProcess::Clock::now()).count();
    const int ready = ::poll(fds.data(), fds.size(), static_cast<int>(std::clamp(wait_ms + 1.0, 0.0, 1e9)));
    std::vector<std::unique_ptr<ActiveTrial>> still;
    for (std::size_t i = 0; i < active.size(); ++i) {
      ActiveTrial& t = *active[i];
      bool ended = false, timed_out = false;
      if (ready > 0 && (fds[i].revents & (POLLIN | POLLHUP | POLLERR))) ended = !t.process->read();
      if (!ended && WorkerProcess::Clock::now() > t.process->deadline()) ended = timed_out = true;
      if (!ended) {
        still.push_back(std::move(active[i]));
        continue;
      }
      settle(t, t.process->finish(timed_out));
    }
    active = std::move(still);
  }

  /// After the worker ended: every synthesiser still owed a record gets a failure record.
  void settle(ActiveTrial& t, const WorkerOutcome& outcome) {
    std::string status = "error", why = "worker ended without a record";
    if (outcome.kind == WorkerOutcome::Kind::crashed) {
      status = "crash";
      why = "worker died with " + signal_name(outcome.signal) + " during stage " + t.stage;
    } else if (outcome.kind == WorkerOutcome::Kind::timed_out) {
      status = "timeout";
      char text[128];
      std::snprintf(text, sizeof text, "stage %s exceeded its time limit of %.3g s", t.stage.c_str(), t.stage_limit_s);
      why = text;
    } else if (!outcome.messages.empty() && outcome.messages.back().rfind("worker-exception: ", 0) == 0) {
      why = outcome.messages.back().substr(18);
    }
    for (const std::string& label : std::set<std::string>(t.owed)) {
      json partial = label == t.child ? t.child_partial : t.partial;
      partial["synthesizer"] = label;
      json r = detail::failure_record(partial, t.stage, status, why);
      r["wall_time_s"] = outcome.wall_time_s;
      write_(r);
    }
  }

  void run_in_process(const detail::TrialUnit& unit) {
    ActiveTrial t;
    t.unit = &unit;
    for (int g : unit.grasp_indices) t.owed.insert(detail::synthesizer_label(e_, g));
    if (unit.grasp_indices.empty()) t.owed.insert("-");
    const WorkerOutcome outcome = run_in_worker(
        [&](WorkerChannel& channel) { detail::run_trial(e_, seed_, plugins_, unit, false, artifacts_root_, channel); }, 0.0,
        [&](const std::string& line) { return on_message(t, line); }, false);
    settle(t, outcome);
  }

  const Experiment& e_;
  std::uint64_t seed_;
  const PipelinePlugins& plugins_;
  bool isolate_;
  fs::path artifacts_root_;
  std::function<void(const json&)> write_;
};

/// --resume on a folder whose records came from another experiment (or seed, or version) would
/// mix results: refuse, naming every part that changed (exit 2 through ResumeMismatchError).
void refuse_changed_experiment(const fs::path& dir, const Json& info, const ExperimentFingerprint& now) {
  ExperimentFingerprint before;
  for (const auto& [key, value] : info["parts"].items()) before.parts[key] = value.get<std::string>();
  const std::vector<std::string> changed = now.differences(before);
  if (changed.empty()) return;
  std::string text = dir.string() + ": --resume refused: the experiment differs from the one that wrote these records:";
  for (const auto& c : changed) text += "\n  " + c;
  throw ResumeMismatchError(text + "\nuse --overwrite to start again, or another --out");
}

void write_run_info(const fs::path& dir, const Experiment& e, const ExperimentFingerprint& print, int trials,
                    const std::optional<Shard>& shard) {
  json parts = json::object();
  for (const auto& [key, value] : print.parts) parts[key] = value;
  json info = {{"experiment_file", fs::absolute(e.file).lexically_normal().string()},
               {"hash", print.hash()},
               {"parts", parts},
               {"trials", trials}};
  if (shard) info["shard"] = shard->text();
  write_file_atomic(dir / "experiment_hash.json", json_pretty(info) + "\n");
}

/// A part of a sharded run resumes only as the same part: another K/N would hold other trials.
void refuse_other_shard(const fs::path& dir, const Json& info, const std::optional<Shard>& shard) {
  const std::string before = info.value("shard", "");
  const std::string now = shard ? shard->text() : "";
  if (before == now) return;
  throw ResumeMismatchError(dir.string() + ": --resume refused: the folder holds " +
                            (before.empty() ? std::string("an unsharded run") : "shard " + before) + ", not " +
                            (now.empty() ? std::string("an unsharded run") : "shard " + now) +
                            "; use the same --shard, or another --out");
}

/// Both refusals from the one experiment_hash.json the folder keeps.
void refuse_another_run(const fs::path& dir, const ExperimentFingerprint& now, const std::optional<Shard>& shard) {
  Json info;
  try {
    info = load_run_info(dir);
  } catch (const Error&) {
    throw ResumeMismatchError(dir.string() + ": --resume needs experiment_hash.json, which this folder lacks "
                                             "(written by an older graspbench?); use --overwrite or another --out");
  }
  refuse_changed_experiment(dir, info, now);
  refuse_other_shard(dir, info, shard);
}

/// The records the run (or its shard) holds when complete.
int record_count(const Experiment& e, int trials, const std::optional<Shard>& shard) {
  const int scene_count = e.scenes.empty() ? 1 : static_cast<int>(e.scenes.size());
  int units = 0;
  for (int i = 0; i < scene_count * trials; ++i) units += (!shard || shard->holds(i)) ? 1 : 0;
  return units * (e.grasp.empty() ? 1 : static_cast<int>(e.grasp.size()));
}

}  // namespace

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  auto number = [&](const std::string& part) {
    if (part.empty() || part.size() > 9 || part.find_first_not_of("0123456789") != std::string::npos) return -1;
    return std::stoi(part);
  };
  Shard shard;
  if (slash != std::string::npos) {
    shard.index = number(text.substr(0, slash));
    shard.count = number(text.substr(slash + 1));
  }
  if (slash == std::string::npos || shard.count < 1 || shard.index < 1 || shard.index > shard.count) {
    throw Error("shard '" + text + "': expected K/N with 1 <= K <= N, e.g. 2/4");
  }
  return shard;
}

/// Each checker's prepare() on one sample of every scene the run still has trials of, in the host
/// before the workers fork, so that what it caches (e.g. convex decompositions) is inherited.
/// Scenes are prepared on up to `jobs` threads, all joined before any fork.
void prepare_checkers(const PipelinePlugins& plugins, const std::vector<detail::TrialUnit>& units, int jobs,
                      bool quiet) {
  std::vector<const SceneFile*> scenes;
  for (const auto& unit : units) {
    if (unit.scene_file && std::find(scenes.begin(), scenes.end(), unit.scene_file) == scenes.end()) {
      scenes.push_back(unit.scene_file);
    }
  }
  if (scenes.empty() || plugins.checkers.empty()) return;
  if (!quiet) {
    std::cerr << "preparing " << plugins.checkers.size() << " checker(s) on " << scenes.size() << " scene(s)\n";
  }
  std::atomic<std::size_t> next{0};
  auto prepare_some = [&]() {
    for (std::size_t i = next++; i < scenes.size(); i = next++) {
      try {
        Rng rng(0);  // a sample for its objects only: the trials draw their own poses
        const Scene scene = scenes[i]->sample(rng);
        for (const auto& checker : plugins.checkers) checker.plugin->prepare(scene);
      } catch (const std::exception&) {
        // The trials meet the same error and record it.
      }
    }
  };
  std::vector<std::thread> threads;
  const std::size_t count = std::min(scenes.size(), static_cast<std::size_t>(std::max(1, jobs)));
  for (std::size_t t = 1; t < count; ++t) threads.emplace_back(prepare_some);
  prepare_some();
  for (auto& thread : threads) thread.join();
}

int default_jobs() {
  const unsigned cores = std::thread::hardware_concurrency();
  return cores == 0 ? 1 : static_cast<int>(cores);
}

void check_experiment(const Experiment& e, const Registry& registry) {
  for (const auto& s : e.scenes) SceneFile(s.file, s.object_file);
  create_pipeline_plugins(e, registry);
}

RunSummary run_experiment(const Experiment& e, const Registry& registry, const RunOptions& options) {
  const int trials = options.trials.value_or(e.trials);
  const std::uint64_t seed = options.seed.value_or(e.seed);
  const fs::path dir = options.out_dir.empty() ? fs::path("results") / e.name : options.out_dir;
  RunSummary summary;
  summary.results_file = dir / "results.jsonl";

  // Everything that can fail on configuration fails here, before a single record is written.
  std::vector<SceneFile> scene_files;
  for (const auto& s : e.scenes) scene_files.emplace_back(s.file, s.object_file);
  const PipelinePlugins plugins = create_pipeline_plugins(e, registry);
  const ExperimentFingerprint print = fingerprint(e, seed);
  make_output_folder(dir);
  const FolderLock lock(dir);  // held until the summaries are written
  prepare_output(summary.results_file, options);

  std::set<std::string> done;
  if (options.resume) {
    const auto records = detail::read_results(summary.results_file, true);
    // The records' own experiment name and seed first (the plainest message), then the
    // fingerprint of everything else, naming each part that changed.
    detail::check_resume_matches(summary.results_file, records, e.name, seed);
    if (!records.empty()) {
      refuse_another_run(dir, print, options.shard);
    }
    for (const auto& r : records) done.insert(detail::record_key(r));
  }
  write_run_info(dir, e, print, trials, options.shard);
  write_file_atomic(dir / "experiment.yaml", read_input_file(e.file, "experiment file", std::uintmax_t(1) << 26));
  const std::string hash = print.hash();

  const auto units = plan_trials(e, trials, scene_files, options.shard, done, &summary.records_skipped);
  const int jobs = std::max(1, options.jobs.value_or(default_jobs()));
  prepare_checkers(plugins, units, jobs, options.quiet);
  detail::Progress progress(record_count(e, trials, options.shard), options.quiet);
  progress.skip(summary.records_skipped);
  AppendFile out(summary.results_file);
  TrialScheduler scheduler(e, seed, plugins, options.isolate, e.artifacts ? dir / "records" : fs::path(),
                           [&](const json& written) {
                             json record = written;
                             record["id"] = record_id(record.value("scene", "-"), record.value("trial", -1),
                                                      record.value("synthesizer", "-"));
                             record["experiment_hash"] = hash;
                             // One write per record: survives a crash of the host itself.
                             out.append(json_line(record) + '\n');
                             ++summary.records_written;
                             if (is_failure(record)) ++summary.failed;
                             progress.done(record.value("scene", "-") + " #" +
                                           std::to_string(record.value("trial", -1)) + " " +
                                           record.value("synthesizer", "-") + ": " + record.value("status", "?"));
                           });
  scheduler.run(units, jobs);
  progress.finish();
  out.sync();
  // With --resume, failures recorded by an earlier run count too.
  if (options.resume) {
    summary.failed = 0;
    for (const auto& r : detail::read_results(summary.results_file, false)) summary.failed += is_failure(r) ? 1 : 0;
  }
  write_summaries(e, dir);
  summary.summary_csv = dir / "summary.csv";
  summary.summary_md = dir / "summary.md";
  return summary;
}

}  // namespace graspbench
