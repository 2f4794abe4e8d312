// The runner: head-to-head synthesisers, crash/timeout/error records, determinism, resume.
#include "test_support.hpp"

#include <graspbench/runner.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace graspbench {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

std::string experiment_text(const fs::path& cloud) {
  return "name: runner_test\nseed: 11\ntrials: 2\ngripper: gripper.yaml\n"
         "pipeline:\n"
         "  sensor: {plugin: pcd_file, params: {path: " + cloud.string() + ", T_world_camera_xyz_m: [0, 0, 0.8], "
         "T_world_camera_rpy_rad: [3.141592653589793, 0, 0]}}\n"
         "  segmenter: {plugin: table_segmenter}\n"
         "  grasp:\n"
         "    - {plugin: misbehaving_synthesizer, label: good}\n"
         "    - {plugin: misbehaving_synthesizer, label: segv, params: {mode: segfault}}\n"
         "    - {plugin: misbehaving_synthesizer, label: hang, params: {mode: hang}, time_limit_s: 0.5}\n"
         "    - {plugin: misbehaving_synthesizer, label: throws, params: {mode: throw}}\n";
}

using test::read_jsonl;

class RunnerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    test::write_test_gripper(dir_);
    file_ = dir_.write("exp.yaml", experiment_text(test::write_table_cloud(dir_)));
  }
  RunSummary run(const fs::path& out, bool resume = false) {
    RunOptions options;
    options.out_dir = out;
    options.resume = resume;
    options.quiet = true;
    return run_experiment(load_experiment(file_, registry_), registry_, options);
  }
  test::TempDir dir_;
  fs::path file_;
  Registry registry_{test::test_plugin_path()};
};

TEST_F(RunnerTest, MisbehavingPluginsAreRecordedAndTheRunCompletes) {
  const RunSummary summary = run(dir_.path() / "out");
  EXPECT_EQ(summary.records_written, 8);
  EXPECT_EQ(summary.failed, 6);
  const auto records = read_jsonl(summary.results_file);
  ASSERT_EQ(records.size(), 8u);
  std::map<std::string, std::string> status_of;
  for (const auto& r : records) status_of[r["synthesizer"].get<std::string>()] = r["status"];
  EXPECT_EQ(status_of["good"], "ok");
  EXPECT_EQ(status_of["segv"], "crash");
  EXPECT_EQ(status_of["hang"], "timeout");
  EXPECT_EQ(status_of["throws"], "error");
  for (const auto& r : records) {
    // Perception ran before the synthesiser failed, and the record keeps what it measured.
    EXPECT_EQ(r["stages"]["sensor"]["status"], "ok");
    EXPECT_GT(r["object_points"].get<int>(), 100);
    if (r["synthesizer"] == "segv") {
      EXPECT_EQ(r["failed_stage"], "grasp");
      EXPECT_NE(r["message"].get<std::string>().find("SIGSEGV"), std::string::npos);
    }
    if (r["synthesizer"] == "throws") {
      EXPECT_NE(r["message"].get<std::string>().find("told to throw"), std::string::npos);
    }
  }
  EXPECT_TRUE(fs::exists(summary.summary_csv));
  std::ifstream md(summary.summary_md);
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("| - | good | 2 | 2 |"), std::string::npos) << text;
}

TEST_F(RunnerTest, SameSeedSameResultsAndSynthesisersSeeIdenticalInput) {
  // With several jobs records arrive in any order: compare them in the order of their ids.
  auto by_id = [](std::vector<json> records) {
    std::sort(records.begin(), records.end(), [](const json& x, const json& y) { return x["id"] < y["id"]; });
    return records;
  };
  const auto a = by_id(read_jsonl(run(dir_.path() / "a").results_file));
  const auto b = by_id(read_jsonl(run(dir_.path() / "b").results_file));
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i]["status"], b[i]["status"]);
    EXPECT_EQ(a[i]["object_points"], b[i]["object_points"]);
    if (a[i]["status"] == "ok") {
      EXPECT_EQ(a[i]["stages"]["grasp"]["best"], b[i]["stages"]["grasp"]["best"]);
    }
  }
  // Trial 0 and trial 1 draw different numbers: the seeded score differs.
  EXPECT_NE(a[0]["stages"]["grasp"]["best"]["score"], a[4]["stages"]["grasp"]["best"]["score"]);
}

TEST_F(RunnerTest, ResumeSkipsWrittenRecordsAndRepairsATornLine) {
  const fs::path out = dir_.path() / "out";
  run(out);
  EXPECT_THROW(run(out), ResultsExistError);
  // Drop the last record and leave half a line, as a crash mid-write would.
  auto records = read_jsonl(out / "results.jsonl");
  {
    std::ofstream rewrite(out / "results.jsonl", std::ios::trunc);
    for (std::size_t i = 0; i + 1 < records.size(); ++i) rewrite << records[i].dump() << '\n';
    rewrite << "{\"experiment\": \"runner_te";
  }
  const RunSummary resumed = run(out, true);
  EXPECT_EQ(resumed.records_written, 1);
  EXPECT_EQ(resumed.records_skipped, 7);
  EXPECT_EQ(resumed.failed, 6);
  EXPECT_EQ(read_jsonl(out / "results.jsonl").size(), 8u);
}

TEST(RunnerPrepare, CheckersPrepareEachSceneOnceInTheHostBeforeTheTrialsFork) {
  // Two scenes, two trials each, every trial in its own forked worker: each check sees both
  // scenes prepared, by the host (an ancestor), and none prepared again in the worker.
  test::TempDir dir;
  test::write_test_gripper(dir);
  const std::string scene = std::string(GRASPBENCH_SOURCE_DIR) + "/objects/scenes/table_single.yaml";
  const std::string box = std::string(GRASPBENCH_SOURCE_DIR) + "/objects/box/object.yaml";
  const fs::path file = dir.write(
      "exp.yaml", "name: prepare_test\nseed: 3\ntrials: 2\ngripper: gripper.yaml\n"
                  "scenes:\n  - {file: " + scene + "}\n  - {file: " + scene + ", object: " + box + "}\n"
                  "pipeline:\n  sensor: {plugin: depth_camera}\n  segmenter: {plugin: table_segmenter}\n"
                  "  grasp:\n    - {plugin: misbehaving_synthesizer, label: good}\n"
                  "  checker: {plugin: prepare_probe_checker}\n");
  Registry registry(test::test_plugin_path());
  RunOptions options;
  options.out_dir = dir.path() / "out";
  options.quiet = true;
  options.jobs = 2;  // the scenes are prepared on two threads
  const RunSummary summary = run_experiment(load_experiment(file, registry), registry, options);
  const auto records = read_jsonl(summary.results_file);
  ASSERT_EQ(records.size(), 4u);
  for (const auto& r : records) {
    ASSERT_EQ(r["status"], "ok") << r.dump();
    const json& values = r["stages"]["checker"]["checks"][0]["diagnostics"]["values"];
    EXPECT_EQ(values["prepared_scenes"], 2) << r["id"];
    EXPECT_EQ(values["prepared_in_an_ancestor"], 1) << r["id"];
  }
}

}  // namespace
}  // namespace graspbench
