// One full physics check (settle, approach, close, lift, shake, hold) per iteration, on mesh
// objects of a few thousand triangles (issue 5: >= 20 checks/s per core).
//
// Counters per case:
//   <phase>_ms        wall time of each phase per check (CheckResult diagnostics step_times_s);
//                     on a loaded machine read them as shares of the CPU column, not as costs;
//   checks_per_s      iterations / CPU time (the figure of merit, per core);
//   steps, points     physics steps of the check, mean contact points per step (each point is a
//                     normal and two friction rows of the solver: the main cost driver);
//   manifolds         mean contact manifolds per step (one per piece pair whose boxes overlap);
//   hidden            mean points a step kept from the solver inside a link's patch (of `points`);
//   n_<phase>, pts_<phase>  steps of each phase and its mean contact points a step (last check);
//   pieces            convex pieces of the object after merging;
//   approach_skipped  1 when the approach was not simulated (its swept volume clears everything);
//   clearance_mm      the swept volume's measured clearance (approach_clearance_m) [mm];
//   skipped_mm, saved the approach travel not simulated (approach_skipped_m) [mm] and the steps
//                     it saved (approach_steps_saved): the whole approach, or its clear prefix;
//   label             the outcome, or "UNEXPECTED ..." when it differs from the expected one.
// Run: build/bench/bullet_check_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Instruction counts (stable on a noisy machine):
//   valgrind --tool=callgrind build/bench/bullet_check_bench --benchmark_filter=Mug --benchmark_min_time=0.001
#include "../test/test_support.hpp"
#include "bullet_checker.hpp"

#include <graspbench/gripper.hpp>
#include <graspbench/mesh.hpp>
#include <graspbench/primitives.hpp>

#include <benchmark/benchmark.h>

#include <map>

namespace graspbench::bullet_check {
namespace {

namespace t = testing;

Eigen::Isometry3d at(const Eigen::Vector3d& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = p;
  return T;
}

void run(benchmark::State& state, const Scene& scene, const Grasp& grasp, const GripperModel& gripper,
         const std::string& expected) {
  const CheckConfig config;
  CheckRequest request;
  request.scene = &scene;
  request.grasp = &grasp;
  request.gripper = &gripper;
  {
    // Warm the decomposition and shape caches outside the timed loop: an experiment decomposes
    // each object once and then checks many grasps on it.
    Rng rng(1);
    (void)run_check(config, request, rng);
  }
  std::map<std::string, double> phase_s;
  CheckResult last;  // the counters below describe the last check (every check is the same run)
  for (auto _ : state) {
    Rng rng(1);
    CheckResult r = run_check(config, request, rng);
    for (const auto& [name, s] : r.diagnostics.step_times_s) phase_s[name] += s;
    benchmark::DoNotOptimize(r.slip_m);
    last = std::move(r);
  }
  const std::string outcome =
      last.status == Status::ok ? std::string(to_string(last.outcome)) : "error: " + last.message;
  const auto& v = last.diagnostics.values;
  auto value = [&v](const std::string& name) { return v.count(name) ? v.at(name) : 0.0; };
  for (const auto& [name, s] : phase_s) state.counters[name + "_ms"] = 1e3 * s / state.iterations();
  // CPU time per iteration is only known to the reporter; kIsIterationInvariantRate divides by it.
  state.counters["checks_per_s"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["steps"] = value("steps");
  for (const std::string phase : {"settle", "approach", "close", "lift", "shake", "hold"}) {
    const double n = value(phase + "_steps");
    state.counters["n_" + phase] = n;
    state.counters["pts_" + phase] = n > 0 ? value(phase + "_contact_points") / n : 0.0;
  }
  state.counters["points"] = value("contact_points_per_step");
  state.counters["hidden"] = value("hidden_points_per_step");
  state.counters["manifolds"] = value("manifolds_per_step");
  state.counters["pieces"] = value("convex_pieces");
  state.counters["approach_skipped"] = value("approach_skipped");
  state.counters["clearance_mm"] = 1e3 * value("approach_clearance_m");
  state.counters["skipped_mm"] = 1e3 * value("approach_skipped_m");
  state.counters["saved"] = value("approach_steps_saved");
  state.counters["pairs_skipped"] = value("separated_pairs_skipped");
  state.counters["pairs_held"] = value("separated_pairs_held");
  state.counters["pairs_unproved"] = value("separated_pairs_unproved");
  state.SetLabel(outcome == expected ? outcome : "UNEXPECTED " + outcome + " (wanted " + expected + ")");
}

// Concave cup (3 584 triangles), split into convex cells; parallel jaw across its body.
void BM_CheckCupParallelJaw(benchmark::State& state) {
  const Scene scene = t::table_scene(
      make_object("cup", t::cup_mesh(0.035, 0.005, 0.1, 0.008, 64, 13), 0.25, 0.8), at({0, 0, 0}));
  run(state, scene, t::top_down_grasp({0, 0, 0.07}), t::parallel_jaw(), "success");
}
BENCHMARK(BM_CheckCupParallelJaw)->Unit(benchmark::kMillisecond);

// Convex cylinder (2 000 triangles, one hull reduced to 48 vertices); under-actuated side grasp.
void BM_CheckCylinderUnderactuated(benchmark::State& state) {
  const Scene scene = t::table_scene(make_object("can", make_cylinder_mesh(0.02, 0.15, 500), 0.2, 0.8),
                                     at({0, 0, 0.075}));
  run(state, scene, t::side_grasp({0, 0, 0.08}), t::underactuated(), "success");
}
BENCHMARK(BM_CheckCylinderUnderactuated)->Unit(benchmark::kMillisecond);

// The shipped mug (1 600 triangles, its own 57 convex pieces) in the Lacquey Fetch of the
// default experiment, side grasp across the body at mid-height, handle pointing away (+x).
void BM_CheckShippedMugLacqueyFetch(benchmark::State& state) {
  const Scene scene =
      t::table_scene(load_object(GRASPBENCH_SOURCE_DIR "/objects/mug/object.yaml"), at({0, 0, 0}));
  run(state, scene, t::side_grasp({0, 0, 0.05}),
      load_gripper(GRASPBENCH_SOURCE_DIR "/configs/grippers/lacquey_fetch.yaml"), "success");
}
BENCHMARK(BM_CheckShippedMugLacqueyFetch)->Unit(benchmark::kMillisecond);

// The shipped mug in the 85 mm parallel jaw, top-down on its wall (one pad inside, one outside).
void BM_CheckShippedMugParallelJaw(benchmark::State& state) {
  const Scene scene =
      t::table_scene(load_object(GRASPBENCH_SOURCE_DIR "/objects/mug/object.yaml"), at({0, 0, 0}));
  Grasp grasp = t::top_down_grasp({0, 0.039, 0.07});
  grasp.opening_width_m = 0.03;
  run(state, scene, grasp, t::parallel_jaw(), "success");
}
BENCHMARK(BM_CheckShippedMugParallelJaw)->Unit(benchmark::kMillisecond);

// The shipped mug in each shipped gripper file (issue 9's speed goal: >= 40 checks/s per core
// for every gripper type): side grasps across the body at mid-height, handle away (+x), for the
// C-shape hands; the Franka Hand (80 mm, narrower than the 82 mm body) pinches the wall top-down.
Scene shipped_mug_scene() {
  return t::table_scene(load_object(GRASPBENCH_SOURCE_DIR "/objects/mug/object.yaml"), at({0, 0, 0}));
}
GripperModel shipped_gripper(const char* name) {
  return load_gripper(std::string(GRASPBENCH_SOURCE_DIR "/configs/grippers/") + name + ".yaml");
}
void BM_CheckShippedMugFrankaHand(benchmark::State& state) {
  Grasp grasp = t::top_down_grasp({0, 0.039, 0.07});
  grasp.opening_width_m = 0.03;
  run(state, shipped_mug_scene(), grasp, shipped_gripper("franka_hand_like"), "success");
}
BENCHMARK(BM_CheckShippedMugFrankaHand)->Unit(benchmark::kMillisecond);
void BM_CheckShippedMugRobotiq2F85(benchmark::State& state) {
  run(state, shipped_mug_scene(), t::side_grasp({0, 0, 0.05}), shipped_gripper("robotiq_2f85"), "success");
}
BENCHMARK(BM_CheckShippedMugRobotiq2F85)->Unit(benchmark::kMillisecond);
void BM_CheckShippedMugRobotiq3F(benchmark::State& state) {
  run(state, shipped_mug_scene(), t::side_grasp({0, 0, 0.08}), shipped_gripper("robotiq_3f"), "success");
}
BENCHMARK(BM_CheckShippedMugRobotiq3F)->Unit(benchmark::kMillisecond);

// 5 cm box (12 triangles): the floor of the cost.
void BM_CheckBoxParallelJaw(benchmark::State& state) {
  const Scene scene = t::table_scene(make_object("box", make_box_mesh(Eigen::Vector3d::Constant(0.05)), 0.1, 0.8),
                                     at({0, 0, 0.025}));
  run(state, scene, t::top_down_grasp({0, 0, 0.025}), t::parallel_jaw(), "success");
}
BENCHMARK(BM_CheckBoxParallelJaw)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace graspbench::bullet_check

BENCHMARK_MAIN();
