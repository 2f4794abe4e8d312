// Results folders as a whole (graspbench/results_folder.hpp): record comparison, `graspbench
// diff` and `graspbench merge` of a sharded run's folders.
#include <graspbench/results_folder.hpp>

#include "run/runner_internal.hpp"

#include <graspbench/pipeline.hpp>
#include <graspbench/safe_io.hpp>

#include <fstream>
#include <functional>
#include <map>
#include <set>

namespace graspbench {

namespace fs = std::filesystem;

namespace {

void compare_into(const Json& a, const Json& b, const std::string& path, const std::string& name_a,
                  const std::string& name_b, std::vector<std::string>* out) {
  if (a.is_object() && b.is_object()) {
    for (const auto& [key, value] : a.items()) {
      if (is_timing_field(key)) continue;
      if (!b.contains(key)) {
        out->push_back(path + key + ": " + name_a + ", not " + name_b);
        continue;
      }
      compare_into(value, b[key], path + key + ".", name_a, name_b, out);
    }
    for (const auto& [key, value] : b.items()) {
      if (!is_timing_field(key) && !a.contains(key)) out->push_back(path + key + ": " + name_b + ", not " + name_a);
    }
    return;
  }
  if (a.is_array() && b.is_array() && a.size() == b.size()) {
    for (std::size_t i = 0; i < a.size(); ++i)
      compare_into(a[i], b[i], path + std::to_string(i) + ".", name_a, name_b, out);
    return;
  }
  if (a != b) {
    out->push_back(path.substr(0, path.size() - 1) + ": " + name_a + " " + a.dump() + ", " + name_b + " " + b.dump());
  }
}

std::string record_id_of(const Json& r) {
  if (r.contains("id") && r["id"].is_string()) return r["id"].get<std::string>();
  return record_id(r.value("scene", "-"), r.value("trial", -1), r.value("synthesizer", "-"));
}

/// A folder's results.jsonl, which must exist.
fs::path results_file_of(const fs::path& dir) {
  const fs::path file = dir / "results.jsonl";
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw Error(file.string() + ": not found (a folder written by `graspbench run` has one)");
  return file;
}

/// The run descriptions of the folders, refusing folders that cannot be parts of one run.
std::vector<Json> matching_run_infos(const std::vector<fs::path>& dirs) {
  std::vector<Json> infos;
  for (const auto& d : dirs) infos.push_back(load_run_info(d));
  auto field = [](const Json& info, const char* key) { return info.contains(key) ? info[key].dump() : "null"; };
  auto shard_count = [](const Json& info) {
    const std::string s = info.value("shard", "");
    return s.empty() ? std::string("none") : s.substr(s.find('/') + 1);
  };
  for (std::size_t i = 1; i < infos.size(); ++i) {
    for (const char* key : {"hash", "trials"}) {
      if (field(infos[i], key) != field(infos[0], key)) {
        throw MergeMismatchError(dirs[i].string() + " and " + dirs[0].string() + " are not parts of one run: " + key +
                                 " " + field(infos[i], key) + " vs " + field(infos[0], key) +
                                 " (experiment_hash.json); merge only the folders of one experiment and seed");
      }
    }
    if (shard_count(infos[i]) != shard_count(infos[0])) {
      throw MergeMismatchError(dirs[i].string() + " and " + dirs[0].string() + " are parts of different splits: shards " +
                               infos[i].value("shard", "none") + " and " + infos[0].value("shard", "none"));
    }
  }
  return infos;
}

/// Every record id of the experiment in the unsharded run's order (scene, trial, synthesiser).
std::vector<std::string> expected_ids(const Experiment& e, int trials) {
  std::vector<std::string> ids;
  const std::size_t scenes = e.scenes.empty() ? 1 : e.scenes.size();
  for (std::size_t s = 0; s < scenes; ++s) {
    const std::string label = e.scenes.empty() ? "-" : e.scenes[s].label;
    for (int t = 0; t < trials; ++t) {
      if (e.grasp.empty()) ids.push_back(record_id(label, t, "-"));
      for (const auto& g : e.grasp) ids.push_back(record_id(label, t, g.label));
    }
  }
  return ids;
}

std::vector<std::string> absent_shards(const std::vector<Json>& infos) {
  const std::string first = infos.front().value("shard", "");
  if (first.empty()) return {};
  const int count = parse_shard(first).count;
  std::set<std::string> present;
  for (const auto& info : infos) present.insert(info.value("shard", ""));
  std::vector<std::string> absent;
  for (int k = 1; k <= count; ++k) {
    const std::string text = std::to_string(k) + "/" + std::to_string(count);
    if (!present.count(text)) absent.push_back(text);
  }
  return absent;
}

/// A record without the fields that measure the machine, for comparing content.
Json without_timings(const Json& j) {
  if (j.is_object()) {
    Json out = Json::object();
    for (const auto& [key, value] : j.items())
      if (!is_timing_field(key)) out[key] = without_timings(value);
    return out;
  }
  if (j.is_array()) {
    Json out = Json::array();
    for (const auto& v : j) out.push_back(without_timings(v));
    return out;
  }
  return j;
}

/// The line of results.jsonl starting at byte `offset`.
std::string line_at(std::ifstream& in, std::uintmax_t offset) {
  in.clear();
  in.seekg(static_cast<std::streamoff>(offset));
  std::string line;
  std::getline(in, line);
  return line;
}

/// Where the kept copy of each record is: the merge holds ids and offsets, never the records, so
/// a sweep of 10^6 records merges in little memory.
struct Held {
  std::size_t folder = 0;
  std::uintmax_t offset = 0;
  std::size_t content_hash = 0;
};

struct Collected {
  std::map<std::string, Held> records;
};

class Collector {
 public:
  Collector(const std::vector<fs::path>& dirs, const std::set<std::string>& expected, MergeSummary* summary)
      : dirs_(dirs), expected_(expected), summary_(summary) {}

  /// Every folder's records by id; the first copy of an id is kept, later ones are duplicates
  /// (same content, timings aside) or conflicts.
  Collected run() {
    Collected c;
    for (std::size_t f = 0; f < dirs_.size(); ++f) {
      detail::for_each_result(results_file_of(dirs_[f]), [&](Json&& r, const detail::ResultLocation& at) { take(c, f, r, at.offset); });
    }
    return c;
  }

 private:
  void take(Collected& c, std::size_t f, const Json& r, std::uintmax_t offset) {
    const std::string id = record_id_of(r);
    if (!expected_.count(id)) {
      summary_->unexpected.push_back(id + " (in " + dirs_[f].string() + ")");
      return;
    }
    const Held now{f, offset, std::hash<std::string>{}(without_timings(r).dump())};
    const auto [it, inserted] = c.records.emplace(id, now);
    if (inserted) return;
    const fs::path& first = dirs_[it->second.folder];
    if (it->second.content_hash == now.content_hash) {
      summary_->duplicates.push_back(id + " (in " + first.string() + " and " + dirs_[f].string() + ")");
      return;
    }
    std::ifstream in(first / "results.jsonl", std::ios::binary);
    const auto diff = record_differences(Json::parse(line_at(in, it->second.offset)), r, first.string(), dirs_[f].string());
    summary_->conflicts.push_back(id + ": " + (diff.empty() ? std::string("differs") : diff.front()));
  }

  const std::vector<fs::path>& dirs_;
  const std::set<std::string>& expected_;
  MergeSummary* summary_;
};

void copy_artifacts(const std::vector<fs::path>& dirs, const Collected& c, const fs::path& out_dir) {
  for (const auto& [id, held] : c.records) {
    const fs::path source = dirs[held.folder] / "records" / id;
    std::error_code ec;
    if (!fs::is_directory(source, ec)) continue;
    fs::create_directories(out_dir / "records", ec);
    fs::copy(source, out_dir / "records" / id, fs::copy_options::recursive | fs::copy_options::overwrite_existing, ec);
    if (ec) throw IoError((out_dir / "records" / id).string() + ": copying the record's artifacts failed: " + ec.message());
  }
}

/// results.jsonl in the unsharded order, each record's line copied as its folder has it, written
/// to a temporary file and renamed, so the folder never holds half a merge.
int write_merged_results(const std::vector<fs::path>& dirs, const std::vector<std::string>& order, const Collected& c,
                         const fs::path& file) {
  std::vector<std::ifstream> inputs;
  for (const auto& d : dirs) inputs.emplace_back(d / "results.jsonl", std::ios::binary);
  const fs::path temporary = file.string() + ".merging";
  std::error_code ec;
  fs::remove(temporary, ec);
  int written = 0;
  {
    AppendFile out(temporary);
    std::string chunk;
    for (const auto& id : order) {
      const auto it = c.records.find(id);
      if (it == c.records.end()) continue;
      chunk += line_at(inputs[it->second.folder], it->second.offset) + '\n';
      ++written;
      if (chunk.size() > (1u << 20)) {
        out.append(chunk);
        chunk.clear();
      }
    }
    out.append(chunk);
    out.sync();
  }
  fs::rename(temporary, file, ec);
  if (ec) throw IoError(file.string() + ": renaming the merged results into place failed: " + ec.message());
  return written;
}

Json merge_report(const std::vector<fs::path>& dirs, const MergeSummary& s) {
  Json folders = Json::array();
  for (const auto& d : dirs) folders.push_back(fs::absolute(d).lexically_normal().string());
  return {{"folders", folders},           {"records_expected", s.records_expected},
          {"records_written", s.records_written}, {"missing", s.missing},
          {"duplicates", s.duplicates},   {"conflicts", s.conflicts},
          {"unexpected", s.unexpected},   {"shards_absent", s.shards_absent}};
}

void write_merged_folder(const std::vector<fs::path>& dirs, const Json& info, const Experiment& e,
                         const std::vector<std::string>& order, const Collected& c, const MergeOptions& options,
                         MergeSummary* summary) {
  const fs::path& out = options.out_dir;
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw IoError(out.string() + ": creating the output folder failed: " + ec.message());
  const FolderLock lock(out);
  summary->results_file = out / "results.jsonl";
  if (fs::exists(summary->results_file, ec) && !options.overwrite) {
    throw ResultsExistError(summary->results_file.string() + " already exists: pass --overwrite to replace it");
  }
  Json unsharded = info;
  unsharded.erase("shard");
  write_file_atomic(out / "experiment_hash.json", json_pretty(unsharded) + "\n");
  write_file_atomic(out / "experiment.yaml",
                    read_input_file(dirs.front() / "experiment.yaml", "experiment copy", std::uintmax_t(1) << 26));
  copy_artifacts(dirs, c, out);
  summary->records_written = write_merged_results(dirs, order, c, summary->results_file);
  write_summaries(e, out);
  write_file_atomic(out / "merge.json", json_pretty(merge_report(dirs, *summary)) + "\n");
}

}  // namespace

Experiment load_unchanged_experiment(const Json& info, std::uint64_t seed, const Registry& registry,
                                     const std::string& purpose) {
  const fs::path file = info["experiment_file"].get<std::string>();
  Experiment e = load_experiment(file, registry);
  ExperimentFingerprint recorded;
  for (const auto& [key, value] : info["parts"].items()) recorded.parts[key] = value.get<std::string>();
  const std::vector<std::string> changed = fingerprint(e, seed).differences(recorded);
  if (changed.empty()) return e;
  std::string text = file.string() + " changed since the run, so " + purpose + ":";
  for (const auto& c : changed) text += "\n  " + c;
  throw Error(text);
}

bool is_timing_field(const std::string& key) {
  return key == "time_s" || key == "wall_time_s" || key == "step_times_s" || key == "planning_time_s" ||
         key == "simplification_time_s" ||
         (key.size() > 2 && key.compare(key.size() - 2, 2, "_s") == 0 && key.find("time") != std::string::npos);
}

std::vector<std::string> record_differences(const Json& a, const Json& b, const std::string& name_a,
                                            const std::string& name_b) {
  std::vector<std::string> out;
  compare_into(a, b, "", name_a, name_b, &out);
  return out;
}

std::vector<std::string> compare_results_folders(const fs::path& a, const fs::path& b) {
  std::vector<std::string> out;
  const Json info_a = load_run_info(a), info_b = load_run_info(b);
  if (info_a.value("hash", "") != info_b.value("hash", "")) {
    out.push_back("experiment_hash: " + a.string() + " " + info_a.value("hash", "?") + ", " + b.string() + " " +
                  info_b.value("hash", "?"));
  }
  // B by id and offset, then A streamed against it: one record of each in memory at a time.
  std::map<std::string, std::uintmax_t> in_b;
  detail::for_each_result(results_file_of(b), [&](Json&& r, const detail::ResultLocation& at) {
    if (!in_b.emplace(record_id_of(r), at.offset).second) out.push_back(record_id_of(r) + ": held twice in " + b.string());
  });
  std::set<std::string> seen_in_a;
  std::ifstream b_lines(results_file_of(b), std::ios::binary);
  detail::for_each_result(results_file_of(a), [&](Json&& r, const detail::ResultLocation&) {
    const std::string id = record_id_of(r);
    if (!seen_in_a.insert(id).second) out.push_back(id + ": held twice in " + a.string());
    const auto it = in_b.find(id);
    if (it == in_b.end()) {
      out.push_back(id + ": only in " + a.string());
      return;
    }
    for (const auto& d : record_differences(r, Json::parse(line_at(b_lines, it->second)), a.string(), b.string()))
      out.push_back(id + ": " + d);
  });
  for (const auto& [id, offset] : in_b)
    if (!seen_in_a.count(id)) out.push_back(id + ": only in " + b.string());
  return out;
}

MergeSummary merge_results(const std::vector<fs::path>& dirs, const Registry& registry, const MergeOptions& options) {
  if (dirs.empty()) throw Error("merge: no results folder given");
  for (const auto& d : dirs) {
    std::error_code ec;
    if (fs::exists(options.out_dir, ec) && fs::equivalent(d, options.out_dir, ec)) {
      throw Error(d.string() + ": the output folder cannot also be an input of the merge");
    }
  }
  const std::vector<Json> infos = matching_run_infos(dirs);
  const std::string seed = infos.front()["parts"].value("seed", "");
  if (seed.empty() || seed.size() > 20 || seed.find_first_not_of("0123456789") != std::string::npos) {
    throw Error((dirs.front() / "experiment_hash.json").string() + ": parts.seed '" + seed + "' is not a seed");
  }
  const Experiment e = load_unchanged_experiment(infos.front(), std::stoull(seed), registry,
                                                 "the folders' records cannot be merged");
  const std::vector<std::string> order = expected_ids(e, infos.front().value("trials", e.trials));
  MergeSummary summary;
  summary.folders = static_cast<int>(dirs.size());
  summary.records_expected = static_cast<int>(order.size());
  summary.shards_absent = absent_shards(infos);
  const std::set<std::string> expected(order.begin(), order.end());
  const Collected c = Collector(dirs, expected, &summary).run();
  for (const auto& id : order)
    if (!c.records.count(id)) summary.missing.push_back(id);
  write_merged_folder(dirs, infos.front(), e, order, c, options, &summary);
  return summary;
}

}  // namespace graspbench
