// The planner benchmark records a planner that segfaults as `crash` and one that hangs as
// `timeout`, and completes the sweep, writing every output (OMPL log, CSV, table, plots).
#include <graspbench/planner_benchmark.hpp>

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace graspbench {
namespace {

std::string read_all(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(PlannerSweep, CrashingPlannerIsRecordedAndTheSweepCompletes) {
  const std::filesystem::path dir = std::filesystem::path(GRASPBENCH_BINARY_DIR) / "tests" / "sweep_crash_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto yaml = dir / "problem.yaml";
  std::ofstream(yaml) << "kind: planner_benchmark\n"
                         "name: crash_sweep\n"
                         "seed: 3\n"
                         "runs: 3\n"
                         "worker_margin_s: 0.25\n"
                         "time_limits_s: [1.0]\n"  // BiTRRT needed more than 0.5 s for the wall under ASan

                         "robot: {plugin: sim_arm, params: {urdf: "
                      << (std::filesystem::path(GRASPBENCH_SOURCE_DIR) / "robots/ur5/ur5.urdf").string()
                      << "}}\n"
                         "planner: {plugin: ompl, entry_param: planner, params: {simplify: true}}\n"
                         "planners: [RRTConnect, {plugin: crashing_planner, label: Crasher}, BiTRRT, "
                         "{plugin: crashing_planner, params: {planner: hang}, label: Hanger}]\n"
                         "scene:\n"
                         "  table: {pose: {xyz: [0, 0, 0], rpy: [0, 0, 0]}, size_m: [1.5, 1.5]}\n"
                         "  obstacles:\n"
                         "    - {name: wall, pose: {xyz: [0, -0.55, 0.4], rpy: [0, 0, 1.5707963]}, size_m: [0.05, 1.0, 0.8]}\n"
                         "start: [-0.6, -1.2, 1.5, -1.9, -1.57, 0.0]\n"
                         "goal: [0.6, -1.2, 1.5, -1.9, -1.57, 0.0]\n";
  const Registry registry;
  const PlannerBenchmarkProblem problem = load_planner_benchmark(yaml, registry);
  PlannerBenchmarkOptions options;
  options.out_dir = dir / "out";
  std::vector<std::string> progress;
  options.progress = [&](const std::string& line) { progress.push_back(line); };
  const PlannerBenchmarkSummary summary = run_planner_benchmark(problem, registry, options);

  ASSERT_EQ(summary.runs.size(), 12u);
  int crashes = 0, solved = 0, hung = 0;
  for (const auto& r : summary.runs) {
    if (r.planner == "Hanger") {
      EXPECT_EQ(r.status, "timeout") << r.message;
      EXPECT_GE(r.wall_time_s, 2.25 - 0.05);  // killed after 2 x limit + margin
      ++hung;
    } else if (r.planner == "Crasher") {
      EXPECT_EQ(r.status, "crash") << r.message;
      EXPECT_NE(r.message.find("SIGSEGV"), std::string::npos) << r.message;
      ++crashes;
    } else {
      EXPECT_EQ(r.status, "exact") << r.planner << ": " << r.message;
      solved += r.solved;
      EXPECT_GT(r.path_length_rad, 1.2 - 1e-9);  // at least the straight-line distance of joint 1
    }
  }
  EXPECT_EQ(crashes, 3);
  EXPECT_EQ(hung, 3);
  EXPECT_EQ(solved, 6);
  ASSERT_EQ(progress.size(), 12u);
  EXPECT_NE(progress.back().find("[12/12]"), std::string::npos) << progress.back();
  EXPECT_NE(progress.back().find("ETA"), std::string::npos);

  // Outputs. The OMPL log: 3 planners, 3 runs each, crash runs with the Crash enum value (7).
  const std::string log = read_all(dir / "out" / "ompl" / "crash_sweep_1s.log");
  EXPECT_EQ(log.rfind("OMPL version", 0), 0u);
  EXPECT_NE(log.find("4 planners\ngeometric_RRTConnect\n"), std::string::npos);
  EXPECT_NE(log.find("geometric_Hanger\n"), std::string::npos);
  EXPECT_NE(log.find("geometric_Crasher\n"), std::string::npos);
  EXPECT_NE(log.find("status|Unknown status|Invalid start|Invalid goal|Unrecognized goal type|Timeout|"
                     "Approximate solution|Exact solution|Crash|Abort\n"),
            std::string::npos);
  EXPECT_NE(log.find("3 runs\n0; 0; ; ; ; 0; 7; "), std::string::npos) << log;
  const std::string csv = read_all(dir / "out" / "runs.csv");
  EXPECT_NE(csv.find("Crasher,1,0,crash,0"), std::string::npos);
  const std::string table = read_all(dir / "out" / "table.md");
  EXPECT_NE(table.find("| Crasher | — | — | 0 % (3 crashed) |"), std::string::npos) << table;
  EXPECT_NE(table.find("| RRTConnect | "), std::string::npos);
  EXPECT_NE(table.find("| Hanger | — | — | 0 % |"), std::string::npos) << table;
  for (const char* f : {"boxplot_time_1s.png", "boxplot_length_1s.png", "boxplot_time_1s.svg"})
    EXPECT_GT(std::filesystem::file_size(dir / "out" / f), 1000u) << f;
}

}  // namespace
}  // namespace graspbench
