// The pipeline on the shipped plugins (depth_camera -> table_segmenter -> cshape -> bullet_check).
#include "test_support.hpp"

#include <graspbench/runner.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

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

std::vector<json> read_jsonl(const fs::path& file) {
  std::vector<json> out;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(json::parse(line));
  return out;
}

class PipelineTest : public ::testing::Test {
 protected:
  std::vector<json> run(const std::string& yaml, const std::string& name) {
    const fs::path file = dir_.write(name + ".yaml", yaml);
    RunOptions options;
    options.out_dir = dir_.path() / name;
    options.quiet = true;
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

}  // namespace
}  // namespace graspbench
