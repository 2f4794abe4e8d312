// The pipeline on the shipped plugins (depth_camera -> table_segmenter -> cshape -> bullet_check).
#include "test_support.hpp"

#include <graspbench/pipeline.hpp>
#include <graspbench/results_folder.hpp>
#include <graspbench/slurm.hpp>
#include <graspbench/runner.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <functional>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>

namespace graspbench {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

const std::string kSource = GRASPBENCH_SOURCE_DIR;

/// One mug scene of the default experiment; `grasp` and `checker` are the YAML of those stages.
std::string mug_experiment(const std::string& grasp, const std::string& checker, int trials = 2) {
  return "name: pipeline_test\nseed: 2018\ntrials: " + std::to_string(trials) +
         "\ngripper: " + kSource + "/configs/grippers/lacquey_fetch.yaml\n"
         "scenes:\n  - {file: " + kSource + "/objects/scenes/table_single.yaml, object: " + kSource +
         "/objects/mug/object.yaml}\n"
         "pipeline:\n  sensor: {plugin: depth_camera}\n  segmenter: {plugin: table_segmenter}\n"
         "  grasp:\n" + grasp + "  checker:" + checker + "\n";
}

using test::read_jsonl;

/// A record without what measures the machine (times) or names the stage (label, id).
json result_part(json r) {
  std::function<void(json&)> strip = [&](json& j) {
    if (j.is_object()) {
      for (auto it = j.begin(); it != j.end();) {
        const std::string key = it.key();
        if (key == "time_s" || key == "wall_time_s" || key == "step_times_s" || key == "planning_time_s" ||
            key == "simplification_time_s") {
          it = j.erase(it);
        } else {
          strip(*it);
          ++it;
        }
      }
    } else if (j.is_array()) {
      for (auto& e : j) strip(e);
    }
  };
  strip(r);
  r.erase("synthesizer");
  r.erase("id");
  return r;
}

std::map<std::string, json> by_id(const std::vector<json>& records) {
  std::map<std::string, json> out;
  for (const auto& r : records) out[r["id"].get<std::string>()] = r;
  return out;
}

class PipelineTest : public ::testing::Test {
 protected:
  std::vector<json> run(const std::string& yaml, const std::string& name, int jobs = 1, bool resume = false,
                        std::optional<std::uint64_t> seed = std::nullopt) {
    const fs::path file = dir_.write(name + ".yaml", yaml);
    RunOptions options;
    options.out_dir = dir_.path() / name;
    options.quiet = true;
    options.jobs = jobs;
    options.resume = resume;
    options.seed = seed;
    return read_jsonl(run_experiment(load_experiment(file, registry_), registry_, options).results_file);
  }
  test::TempDir dir_;
  Registry registry_{test::test_plugin_path()};
};

TEST_F(PipelineTest, EveryCheckerJudgesTheSameGraspsUnderItsOwnLabel) {
  const auto records = run(mug_experiment("    - {plugin: cshape}\n",
                                          "\n    - {plugin: bullet_check, label: first}\n"
                                          "    - {plugin: bullet_check, label: second, top_n: 2}"),
                           "two_checkers");
  ASSERT_EQ(records.size(), 2u);
  int checked = 0;
  for (const auto& r : records) {
    if (r["status"] != "ok") {
      // No grasp, nothing to judge: no checker may have left a verdict.
      EXPECT_FALSE(r.contains("verdicts")) << r.dump();
      continue;
    }
    ++checked;
    ASSERT_TRUE(r.contains("verdicts")) << r.dump();
    const json& first = r["verdicts"]["first"];
    const json& second = r["verdicts"]["second"];
    EXPECT_EQ(first["checks"].size(), 1u);
    EXPECT_EQ(second["checks"].size(), std::min<std::size_t>(2, r["stages"]["grasp"]["grasps"].get<std::size_t>()));
    // The primary (first) checker keeps the record's single-checker fields.
    EXPECT_EQ(r["check_outcome"], first["outcome"]);
    EXPECT_EQ(r["check_success"], first["success"]);
    EXPECT_EQ(r["stages"]["checker"]["checks"], first["checks"]);
    EXPECT_TRUE(r["stages"].contains("checker:second"));
  }
  EXPECT_GE(checked, 1) << "no trial of the mug gave a grasp to check";
}

TEST_F(PipelineTest, DuplicateCheckerLabelsAreAConfigError) {
  const fs::path file = dir_.write("dup.yaml", mug_experiment("    - {plugin: cshape}\n",
                                                              "\n    - {plugin: bullet_check}\n"
                                                              "    - {plugin: bullet_check}"));
  try {
    load_experiment(file, registry_);
    FAIL() << "duplicate checker labels were accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("pipeline.checker[1].label"), std::string::npos) << e.what();
  }
}

TEST_F(PipelineTest, RenamingOrReorderingGraspStagesGivesIdenticalRecords) {
  const auto a = run(mug_experiment("    - {plugin: cshape}\n    - {plugin: cshape, label: all, params: {mode: all}}\n",
                                    " {plugin: bullet_check}"),
                     "labels_a");
  const auto b = run(mug_experiment("    - {plugin: cshape, label: every, params: {mode: all}}\n"
                                    "    - {plugin: cshape, label: lacquey_first}\n",
                                    " {plugin: bullet_check, label: physics}"),
                     "labels_b");
  ASSERT_EQ(a.size(), 4u);
  ASSERT_EQ(b.size(), 4u);
  std::map<std::string, std::string> renamed = {{"cshape", "lacquey_first"}, {"all", "every"}};
  for (const auto& ra : a) {
    const json* match = nullptr;
    for (const auto& rb : b)
      if (rb["trial"] == ra["trial"] && rb["synthesizer"] == renamed[ra["synthesizer"].get<std::string>()]) match = &rb;
    ASSERT_NE(match, nullptr) << ra.dump();
    json pa = result_part(ra), pb = result_part(*match);
    pa.erase("verdicts");  // keyed by the checker's label, renamed too
    pb.erase("verdicts");
    pa.erase("experiment_hash");
    pb.erase("experiment_hash");
    EXPECT_EQ(pa, pb) << "stage labels changed a result";
  }
}

TEST_F(PipelineTest, PerceptionRunsOncePerTrialAndEverySynthesiserSeesItsResult) {
  const auto records = run(mug_experiment("    - {plugin: cshape}\n    - {plugin: cshape, label: all, params: {mode: all}}\n",
                                          " {plugin: bullet_check}"),
                           "once");
  ASSERT_EQ(records.size(), 4u);
  for (const auto& r : records) {
    for (const auto& s : records) {
      if (s["trial"] != r["trial"]) continue;
      EXPECT_EQ(r["object_points"], s["object_points"]);
      EXPECT_EQ(r["stages"]["segmenter"]["diagnostics"]["values"], s["stages"]["segmenter"]["diagnostics"]["values"]);
      // The perception stages were timed once, in the trial's worker: the same figure in both.
      EXPECT_EQ(r["stages"]["sensor"]["time_s"], s["stages"]["sensor"]["time_s"]);
    }
  }
}

TEST_F(PipelineTest, SameSeedSameRecordsForEveryJobCount) {
  const std::string yaml = mug_experiment("    - {plugin: cshape}\n    - {plugin: misbehaving_synthesizer, label: segv, "
                                          "params: {mode: segfault}}\n",
                                          " {plugin: bullet_check}", 3);
  const auto one = by_id(run(yaml, "jobs1", 1));
  const auto three = by_id(run(yaml, "jobs3", 3));
  ASSERT_EQ(one.size(), 6u);
  ASSERT_EQ(three.size(), one.size());
  for (const auto& [id, r] : one) {
    ASSERT_TRUE(three.count(id)) << id;
    EXPECT_EQ(result_part(r), result_part(three.at(id))) << id;
    // A crashing synthesiser costs its own record only: its sibling of the same trial is unharmed.
    if (r["synthesizer"] == "segv") EXPECT_EQ(r["status"], "crash");
    else EXPECT_NE(r["status"], "crash");
  }
}

TEST_F(PipelineTest, ResumeRefusesAChangedExperimentAndNamesTheChange) {
  run(mug_experiment("    - {plugin: cshape}\n", " {plugin: bullet_check}", 1), "resume");
  try {
    run(mug_experiment("    - {plugin: cshape, params: {mode: all}}\n", " {plugin: bullet_check}", 2), "resume", 1, true);
    FAIL() << "--resume accepted a changed parameter";
  } catch (const ResumeMismatchError& e) {
    EXPECT_NE(std::string(e.what()).find("pipeline.grasp.cshape"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("mode=all"), std::string::npos) << e.what();
  }
  try {
    run(mug_experiment("    - {plugin: cshape}\n", " {plugin: bullet_check}", 2), "resume", 1, true, 7);
    FAIL() << "--resume accepted another seed";
  } catch (const ResumeMismatchError& e) {
    EXPECT_NE(std::string(e.what()).find("recorded with seed 2018, this run uses seed 7"), std::string::npos)
        << e.what();
  }
  // The unchanged experiment resumes: one more trial, the first record kept.
  const auto resumed = run(mug_experiment("    - {plugin: cshape}\n", " {plugin: bullet_check}", 2), "resume", 1, true);
  EXPECT_EQ(resumed.size(), 2u);
  EXPECT_EQ(resumed[0]["experiment_hash"], resumed[1]["experiment_hash"]);
}

TEST_F(PipelineTest, EveryRecordReplaysToTheSameOutcomeAndSlip) {
  // mode: all finds a grasp on every trial of the mug, so every record has checks to reproduce.
  const std::string yaml =
      mug_experiment("    - {plugin: cshape, params: {mode: all}}\n", " {plugin: bullet_check, top_n: 2}", 2);
  const auto records = run(yaml, "replay");
  ASSERT_EQ(records.size(), 2u);
  for (const auto& r : records) {
    ASSERT_TRUE(r.contains("check_outcome")) << r.dump();
    ReplayOptions options;
    options.trace_file = dir_.path() / ("trace_" + r["id"].get<std::string>() + ".jsonl");
    const ReplayResult replay = replay_record(dir_.path() / "replay", r["id"], registry_, options);
    EXPECT_TRUE(replay.differences.empty()) << r["id"] << ": " << replay.differences.front();
    EXPECT_EQ(replay.replayed["check_outcome"], r["check_outcome"]);
    EXPECT_EQ(replay.replayed["stages"]["checker"]["checks"][0]["slip_m"], r["stages"]["checker"]["checks"][0]["slip_m"]);
    EXPECT_TRUE(fs::exists(options.trace_file));
  }
}

TEST_F(PipelineTest, ArtifactsAreSavedPerRecord) {
  const auto records = run(
      "artifacts: true\n" + mug_experiment("    - {plugin: cshape, params: {mode: all}}\n", " {plugin: bullet_check}", 1),
      "artifacts");
  ASSERT_EQ(records.size(), 1u);
  const fs::path dir = dir_.path() / "artifacts" / "records" / records[0]["id"].get<std::string>();
  EXPECT_TRUE(fs::exists(dir / "object.pcd"));
  EXPECT_TRUE(fs::exists(dir / "grasps.json"));
  EXPECT_TRUE(fs::exists(dir / "trace.jsonl"));
  EXPECT_EQ(records[0]["id"], "table_single+mug.t0.cshape");
}

TEST_F(PipelineTest, TheHostRefusesInvalidPluginResultsNamingPluginAndValue) {
  const std::map<std::string, std::string> expected = {{"ok_empty", "status ok with no grasp"},
                                                       {"nan_pose", "non-finite pose"},
                                                       {"skewed_rotation", "not orthonormal"},
                                                       {"negative_opening", "opening_width_m = -0.01"}};
  std::string grasp;
  for (const auto& [mode, text] : expected)
    grasp += "    - {plugin: misbehaving_synthesizer, label: " + mode + ", params: {mode: " + mode + "}}\n";
  const auto records = run(mug_experiment(grasp, " {plugin: bullet_check}", 1), "invalid");
  ASSERT_EQ(records.size(), expected.size());
  for (const auto& r : records) {
    const std::string mode = r["synthesizer"];
    EXPECT_EQ(r["status"], "error") << r.dump();
    EXPECT_EQ(r["failed_stage"], "grasp");
    const std::string message = r.value("message", "");
    EXPECT_NE(message.find("misbehaving_synthesizer"), std::string::npos) << message;
    EXPECT_NE(message.find(expected.at(mode)), std::string::npos) << message;
    EXPECT_FALSE(r.contains("verdicts")) << "an invalid grasp was physics-checked: " << r.dump();
  }
}

// ---- Shards (run --shard K/N) and their merge --------------------------------------------------

/// A CSV file's rows without the columns that measure the machine (headers ending in _s).
std::vector<std::vector<std::string>> csv_without_times(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::vector<std::string>> rows;
  std::vector<bool> keep;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    if (keep.empty()) {
      for (const auto& c : cells) keep.push_back(c.size() < 2 || c.compare(c.size() - 2, 2, "_s") != 0);
    }
    std::vector<std::string> kept;
    for (std::size_t i = 0; i < cells.size() && i < keep.size(); ++i)
      if (keep[i]) kept.push_back(cells[i]);
    rows.push_back(kept);
  }
  return rows;
}

class ShardTest : public PipelineTest {
 protected:
  /// Two scenes (mug, can) x three trials x two synthesisers: twelve records, six trial units.
  const std::string yaml_ = two_scenes(
      mug_experiment("    - {plugin: cshape}\n    - {plugin: cshape, label: all, params: {mode: all}}\n",
                     " {plugin: bullet_check}", 3));

  static std::string two_scenes(std::string yaml) {
    const std::string mug = "/objects/mug/object.yaml}\n";
    const auto at = yaml.find(mug) + mug.size();
    return yaml.insert(at, "  - {file: " + kSource + "/objects/scenes/table_single.yaml, object: " + kSource +
                               "/objects/can/object.yaml}\n");
  }

  fs::path run_part(const std::string& name, std::optional<Shard> shard, std::optional<std::uint64_t> seed = {},
                    bool resume = false) {
    const fs::path file = dir_.write("sharded.yaml", yaml_);
    RunOptions options;
    options.out_dir = dir_.path() / name;
    options.quiet = true;
    options.jobs = 2;
    options.shard = shard;
    options.seed = seed;
    options.resume = resume;
    run_experiment(load_experiment(file, registry_), registry_, options);
    return options.out_dir;
  }
};

TEST(ShardSpec, ParsesKOfNAndRefusesAnythingElse) {
  const Shard s = parse_shard("2/4");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 4);
  EXPECT_EQ(s.text(), "2/4");
  for (const char* bad : {"0/4", "5/4", "2", "/4", "2/", "a/4", "2/4/1", "-1/4", "2/0", ""}) {
    EXPECT_THROW(parse_shard(bad), Error) << bad;
  }
}

TEST(ShardSpec, EveryPartGetsFloorOrCeilOfEachScenesTrialsAndTheRemaindersRotate) {
  // 3 scenes x 5 trials over 4 parts: 15 units, each scene's 5 trials spread 2/1/1/1 and the
  // extra trial of each scene lands on a different part, so the parts hold 4, 4, 4, 3 units.
  const int scenes = 3, trials = 5, parts = 4;
  std::vector<int> total(parts, 0);
  for (int s = 0; s < scenes; ++s) {
    std::vector<int> of_scene(parts, 0);
    for (int t = 0; t < trials; ++t) {
      int owners = 0;
      for (int k = 1; k <= parts; ++k) {
        if (Shard{k, parts}.holds(s * trials + t)) {
          ++owners;
          ++of_scene[static_cast<std::size_t>(k - 1)];
          ++total[static_cast<std::size_t>(k - 1)];
        }
      }
      EXPECT_EQ(owners, 1) << "every unit belongs to exactly one part";
    }
    for (int n : of_scene) EXPECT_TRUE(n == trials / parts || n == trials / parts + 1) << n;
  }
  EXPECT_EQ(total, (std::vector<int>{4, 4, 4, 3}));
}

TEST_F(ShardTest, PartsHoldDisjointTrialsAndMergeIntoTheUnshardedRun) {
  const fs::path full = run_part("full", std::nullopt);
  std::vector<fs::path> parts;
  std::set<std::string> seen;
  for (int k = 1; k <= 3; ++k) {
    parts.push_back(run_part("part" + std::to_string(k), Shard{k, 3}));
    for (const auto& r : read_jsonl(parts.back() / "results.jsonl")) {
      EXPECT_EQ(r["trial"].get<int>() % 3, k - 1) << "part " << k << " ran trial " << r["trial"];
      EXPECT_TRUE(seen.insert(r["id"].get<std::string>()).second) << r["id"] << " ran in two parts";
    }
  }
  EXPECT_EQ(seen.size(), 12u);

  MergeOptions options;
  options.out_dir = dir_.path() / "merged";
  const MergeSummary s = merge_results(parts, registry_, options);
  EXPECT_TRUE(s.complete());
  EXPECT_EQ(s.records_expected, 12);
  EXPECT_EQ(s.records_written, 12);
  EXPECT_TRUE(s.duplicates.empty() && s.shards_absent.empty());

  const auto differences = compare_results_folders(options.out_dir, full);
  EXPECT_TRUE(differences.empty()) << differences.front();
  for (const char* summary : {"summary.csv", "summary_paired.csv", "summary_details.csv"}) {
    EXPECT_EQ(csv_without_times(options.out_dir / summary), csv_without_times(full / summary)) << summary;
  }
  // The unsharded order: scene, then trial, then synthesiser.
  std::vector<std::string> order;
  for (const auto& r : read_jsonl(options.out_dir / "results.jsonl")) order.push_back(r["id"].get<std::string>());
  ASSERT_EQ(order.size(), 12u);
  EXPECT_EQ(order[0], "table_single+mug.t0.cshape");
  EXPECT_EQ(order[1], "table_single+mug.t0.all");
  EXPECT_EQ(order[6], "table_single+can.t0.cshape");
  EXPECT_EQ(order[11], "table_single+can.t2.all");
  EXPECT_EQ(load_run_info(options.out_dir).value("shard", ""), "") << "the merged folder is no shard";
}

TEST_F(ShardTest, MergeRefusesAnotherSeedAndReportsMissingDuplicateAndConflictingRecords) {
  const fs::path a = run_part("a", Shard{1, 2});
  const fs::path b = run_part("b", Shard{2, 2}, 7);
  MergeOptions options;
  options.out_dir = dir_.path() / "merged";
  try {
    merge_results({a, b}, registry_, options);
    FAIL() << "folders of different seeds were merged";
  } catch (const MergeMismatchError& e) {
    EXPECT_NE(std::string(e.what()).find("hash"), std::string::npos) << e.what();
  }

  // Part 1 twice, part 2 not at all; in the copy one record's verdict is changed.
  const fs::path copy = dir_.path() / "a_copy";
  fs::copy(a, copy, fs::copy_options::recursive);
  fs::remove(copy / ".lock");
  auto records = read_jsonl(copy / "results.jsonl");
  ASSERT_EQ(records.size(), 6u);  // units 0, 2, 4 (mug t0, mug t2, can t1) x two synthesisers
  records[0]["status"] = "error";
  std::ofstream(copy / "results.jsonl") << [&] {
    std::string text;
    for (const auto& r : records) text += r.dump() + "\n";
    return text;
  }();
  const MergeSummary s = merge_results({a, copy}, registry_, options);
  EXPECT_FALSE(s.complete());
  EXPECT_EQ(s.shards_absent, (std::vector<std::string>{"2/2"}));
  EXPECT_EQ(s.missing.size(), 6u);  // units 1, 3, 5 x two synthesisers
  EXPECT_EQ(s.duplicates.size(), 5u);
  ASSERT_EQ(s.conflicts.size(), 1u);
  EXPECT_NE(s.conflicts[0].find("status"), std::string::npos) << s.conflicts[0];
  EXPECT_EQ(s.records_written, 6);
  // Merging again over the merged folder needs --overwrite.
  EXPECT_THROW(merge_results({a, copy}, registry_, options), ResultsExistError);
  // An experiment file changed since the parts ran: its records are not these records.
  dir_.write("sharded.yaml", yaml_ + "  # edited\n");
  options.overwrite = true;
  EXPECT_NO_THROW(merge_results({a, copy}, registry_, options)) << "a comment changes no record";
  std::string changed = yaml_;
  changed.replace(changed.find("label: all, params: {mode: all}"), 31, "label: all, params: {mode: first}");
  dir_.write("sharded.yaml", changed);
  try {
    merge_results({a, copy}, registry_, options);
    FAIL() << "merged the records of an experiment file changed since";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("changed since the run"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("pipeline.grasp.all"), std::string::npos) << e.what();
  }
}

TEST_F(ShardTest, APartResumesOnlyAsTheSamePart) {
  const fs::path part = run_part("p", Shard{1, 2});
  try {
    run_part("p", Shard{2, 2}, std::nullopt, true);
    FAIL() << "--resume of part 1/2 as part 2/2 was accepted";
  } catch (const ResumeMismatchError& e) {
    EXPECT_NE(std::string(e.what()).find("shard 1/2, not shard 2/2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(run_part("p", std::nullopt, std::nullopt, true), ResumeMismatchError);
  run_part("p", Shard{1, 2}, std::nullopt, true);
  EXPECT_EQ(read_jsonl(part / "results.jsonl").size(), 6u) << "the same part resumed and added nothing";
}

TEST(SlurmScripts, TheArrayRunsOneShardPerTaskAndTheMergeWaitsForAll) {
  test::TempDir dir;
  SlurmOptions o;
  o.experiment_file = kSource + "/experiments/default.yaml";
  o.out_dir = dir.path() / "sweep";
  o.array_tasks = 4;
  o.cpus_per_task = 2;
  o.time_limit = "1:00:00";
  o.seed = 7;
  o.merge_memory = "12G";
  const SlurmScripts scripts = write_slurm_scripts(o);
  std::ifstream array_in(scripts.array_script), merge_in(scripts.merge_script);
  const std::string array((std::istreambuf_iterator<char>(array_in)), {});
  const std::string merge((std::istreambuf_iterator<char>(merge_in)), {});
  EXPECT_NE(array.find("#SBATCH --array=1-4\n"), std::string::npos) << array;
  EXPECT_NE(array.find("#SBATCH --cpus-per-task=2\n"), std::string::npos);
  EXPECT_NE(array.find("#SBATCH --time=1:00:00\n"), std::string::npos);
  EXPECT_NE(array.find("--shard \"$k/4\" --jobs \"$jobs\""), std::string::npos) << array;
  EXPECT_NE(array.find("--resume --seed 7"), std::string::npos) << array;
  EXPECT_NE(merge.find(" merge \"${shards[@]}\" --out "), std::string::npos) << merge;
  EXPECT_NE(merge.find("#SBATCH --mem=12G\n"), std::string::npos) << merge;
  EXPECT_EQ(array.find("--mem"), std::string::npos) << "the tasks' memory was not asked for";
  for (const auto& f : {scripts.array_script, scripts.merge_script}) {
    EXPECT_EQ(std::system(("bash -n '" + f.string() + "'").c_str()), 0) << f << " is not valid bash";
  }
  o.partition = "gpu;rm -rf /";
  EXPECT_THROW(write_slurm_scripts(o), Error);
  o.partition.clear();
  o.out_dir = dir.path() / "a sweep";  // #SBATCH lines cannot quote a path
  EXPECT_THROW(write_slurm_scripts(o), Error);
}

}  // namespace
}  // namespace graspbench
