// One analytic check (approach sweep, kinematic closing, GWS hulls, load LPs) per iteration on
// the shipped mug (issue 14: >= 1,000 checks/s on one core).
// Run: build/bench/wrench_check_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include "wrench_checker.hpp"

#include <graspbench/gripper.hpp>
#include <graspbench/mesh.hpp>

#include <benchmark/benchmark.h>

#include <cmath>
#include <map>

namespace graspbench::wrench_check {
namespace {

Scene mug_on_table() {
  Scene s;
  s.name = "mug_table";
  s.table = Table{};  // top at z = 0
  SceneObject o;
  o.model = load_object(GRASPBENCH_SOURCE_DIR "/objects/mug/object.yaml");
  s.objects.push_back(o);
  return s;
}

/// Horizontal grasp approaching along world +x, closing along world y (bullet_check's bench).
Grasp side_grasp(const Eigen::Vector3d& centre) {
  Grasp g;
  Eigen::Matrix3d R;
  R.col(1) = Eigen::Vector3d(0, 1, 0);
  R.col(2) = Eigen::Vector3d(1, 0, 0);
  R.col(0) = R.col(1).cross(R.col(2));
  g.T_world_grasp.linear() = R;
  g.T_world_grasp.translation() = centre;
  return g;
}

void run(benchmark::State& state, const Scene& scene, const Grasp& grasp, const GripperModel& gripper,
         const CheckConfig& config) {
  CheckRequest request;
  request.scene = &scene;
  request.grasp = &grasp;
  request.gripper = &gripper;
  (void)run_check(config, request);  // mesh facts cached, as after an experiment's first check
  std::map<std::string, double> phase_s;
  CheckResult r;
  for (auto _ : state) {
    r = run_check(config, request);
    for (const auto& [name, s] : r.diagnostics.step_times_s) phase_s[name] += s;
    benchmark::DoNotOptimize(r.outcome);
  }
  for (const auto& [name, s] : phase_s) state.counters[name + "_us"] = 1e6 * s / state.iterations();
  state.counters["checks_per_s"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["contacts"] = r.contact_count;
  const auto& v = r.diagnostics.values;
  state.counters["linf"] = v.count("linf_computed") ? v.at("linf_computed") : 0;
  state.counters["facets"] = v.count("hull_facets") ? v.at("hull_facets") : 0;
  state.SetLabel(r.status == Status::ok ? std::string(to_string(r.outcome)) : "error: " + r.message);
}

void BM_WrenchMugLacqueyFetch(benchmark::State& state) {
  CheckConfig config;
  config.linf_max_points = state.range(0);
  run(state, mug_on_table(), side_grasp({0, 0, 0.05}),
      load_gripper(GRASPBENCH_SOURCE_DIR "/configs/grippers/lacquey_fetch.yaml"), config);
}
BENCHMARK(BM_WrenchMugLacqueyFetch)->Arg(1000)->Arg(0)->ArgName("linf_max_points")->Unit(benchmark::kMicrosecond);

void BM_WrenchMugParallelJaw(benchmark::State& state) {
  CheckConfig config;
  config.linf_max_points = state.range(0);
  // Top-down on the mug's wall, one pad inside and one outside (bullet_check's bench case).
  Grasp grasp;
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d(-1, 0, 0);
  R.col(1) = Eigen::Vector3d(0, 1, 0);
  R.col(2) = Eigen::Vector3d(0, 0, -1);
  grasp.T_world_grasp.linear() = R;
  grasp.T_world_grasp.translation() = Eigen::Vector3d(0, 0.039, 0.07);
  grasp.opening_width_m = 0.03;
  run(state, mug_on_table(), grasp, load_gripper(GRASPBENCH_SOURCE_DIR "/configs/grippers/franka_hand_like.yaml"),
      config);
}
BENCHMARK(BM_WrenchMugParallelJaw)->Arg(1000)->Arg(0)->ArgName("linf_max_points")->Unit(benchmark::kMicrosecond);

// ---- The L-infinity epsilon alone, both methods on the same wrenches: two soft contacts 4 cm
// either side of the centre of mass, normals 10 degrees off opposing, mu 0.5, 6 cone edges,
// torque scale 6 cm (9 x 9 = 81 Minkowski points).
struct TwoContacts {
  Wrenches scaled;
  std::vector<int> contact_of;
  WrenchModel model;
};

TwoContacts two_contacts() {
  TwoContacts t;
  t.model.friction = 0.5;
  const double tilt = 10.0 * M_PI / 180.0;
  const std::vector<Contact> contacts{
      {Eigen::Vector3d(0.005, 0.04, 0.01), Eigen::Vector3d(std::sin(tilt), std::cos(tilt), 0), 0, 0},
      {Eigen::Vector3d(-0.003, -0.04, 0.0), Eigen::Vector3d(0, -std::cos(tilt), std::sin(tilt)), 1, 0}};
  t.scaled = primitive_wrenches(contacts, t.model, &t.contact_of);
  t.scaled.bottomRows<3>() /= 0.06;
  return t;
}

void BM_LinfEpsilonFacePairs(benchmark::State& state) {
  const TwoContacts t = two_contacts();
  for (auto _ : state) benchmark::DoNotOptimize(epsilon_linf_two_contacts(t.scaled, t.contact_of, t.model));
  state.counters["epsilon"] = epsilon_linf_two_contacts(t.scaled, t.contact_of, t.model);
}
BENCHMARK(BM_LinfEpsilonFacePairs)->Unit(benchmark::kMicrosecond);

void BM_LinfEpsilonMinkowskiHull(benchmark::State& state) {
  const TwoContacts t = two_contacts();
  auto epsilon = [&t] { return hull_quality(minkowski_sum_with_zero(t.scaled, t.contact_of, 2, 1000)).epsilon; };
  for (auto _ : state) benchmark::DoNotOptimize(epsilon());
  state.counters["epsilon"] = epsilon();
}
BENCHMARK(BM_LinfEpsilonMinkowskiHull)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace graspbench::wrench_check

BENCHMARK_MAIN();
