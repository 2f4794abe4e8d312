// Planning time of RRTConnect and BiTRRT on the two benchmark scenes (experiments/planner_benchmark_*.yaml),
// in-process (no worker), medians over repetitions:
//   build-plan/bench/ompl_planner_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include "ompl_planner.hpp"
#include "sim_arm.hpp"

#include <graspbench/planner_benchmark.hpp>

#include <benchmark/benchmark.h>

namespace graspbench::ompl_planner {
namespace {

struct Fixture {
  PlannerBenchmarkProblem problem;
  std::unique_ptr<sim_arm::SimArm> arm;
};

Fixture& fixture(int which) {
  static Fixture fixtures[2];
  Fixture& f = fixtures[which - 1];
  if (!f.arm) {
    f.problem = read_planner_benchmark_file(std::filesystem::path(GRASPBENCH_SOURCE_DIR) /
                                            ("experiments/planner_benchmark_" + std::to_string(which) + ".yaml"));
    sim_arm::SimArmConfig c;
    c.urdf_file = std::filesystem::path(GRASPBENCH_SOURCE_DIR) / "robots/ur5/ur5.urdf";
    c.sidecar = std::filesystem::path(GRASPBENCH_SOURCE_DIR) / "robots/ur5/ur5.yaml";
    f.arm = std::make_unique<sim_arm::SimArm>(c);
    if (f.problem.gripper) f.arm->mount_gripper(*f.problem.gripper);
    f.arm->set_scene(f.problem.scene);
  }
  return f;
}

// `table2`: the paper's Table II parameters; otherwise OMPL's defaults. Resolution as in the
// benchmark files (0.077 rad, MoveIt's 0.005 fraction). Time includes simplification.
void BM_Plan(benchmark::State& state, const char* planner_name, int scene, bool table2) {
  Fixture& f = fixture(scene);
  OmplPlannerConfig c;
  c.planner = planner_name;
  c.collision_check_resolution_rad = 0.077;
  if (table2)
    c.planner_params = merge_planner_params(c.planner, (std::filesystem::path(GRASPBENCH_SOURCE_DIR) /
                                                        "configs/planners/paper_table2.yaml").string(), {});
  OmplPlanner planner(c);
  Rng rng(1);
  int solved = 0, runs = 0;
  double planning = 0;
  for (auto _ : state) {
    const PlanResult r = planner.plan({f.arm.get(), f.problem.start, f.problem.goal, 3.0}, rng);
    solved += r.status == PlanStatus::exact;
    planning += r.planning_time_s;
    ++runs;
  }
  state.counters["solved_fraction"] = static_cast<double>(solved) / runs;
  state.counters["planning_only_ms"] = 1e3 * planning / runs;
}
BENCHMARK_CAPTURE(BM_Plan, RRTConnect_bench1_defaults, "RRTConnect", 1, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Plan, BiTRRT_bench1_defaults, "BiTRRT", 1, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Plan, RRTConnect_bench2_defaults, "RRTConnect", 2, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Plan, BiTRRT_bench2_defaults, "BiTRRT", 2, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Plan, RRTConnect_bench1_table2, "RRTConnect", 1, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Plan, BiTRRT_bench1_table2, "BiTRRT", 1, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Plan, RRTConnect_bench2_table2, "RRTConnect", 2, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Plan, BiTRRT_bench2_table2, "BiTRRT", 2, true)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace graspbench::ompl_planner

BENCHMARK_MAIN();
