// Cost of one arm + gripper collision check through FCL, in a dense scene (benchmark 1's boxes are
// not needed: a table and a ring of boxes around the arm). Reported as medians:
//   build-plan/bench/sim_arm_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include "sim_arm.hpp"

#include <graspbench/rng.hpp>
#include <benchmark/benchmark.h>

#include <map>
#include <random>

namespace graspbench::sim_arm {
namespace {

SimArm& make_arm(const std::string& model) {
  static std::map<std::string, SimArm*> instances;
  if (instances.count(model)) return *instances[model];
  SimArm* instance = [&] {
    SimArmConfig c;
    c.collision_model = model;
    c.urdf_file = std::filesystem::path(GRASPBENCH_SOURCE_DIR) / "robots/ur5/ur5.urdf";
    c.sidecar = std::filesystem::path(GRASPBENCH_SOURCE_DIR) / "robots/ur5/ur5.yaml";
    auto* a = new SimArm(c);
    GripperModel g;
    g.type = GripperType::under_actuated;
    g.max_opening_m = 0.08;
    g.width_m = 0.04;
    g.proximal_length_m = 0.05;
    g.distal_length_m = 0.04;
    g.palm_size_m = Eigen::Vector3d(0.09, 0.12, 0.08);
    g.palm_offset_m = 0.05;
    g.T_flange_grasp.translation() = Eigen::Vector3d(0, 0, 0.13);
    a->mount_gripper(g);
    Scene scene;
    scene.table = Table{};
    scene.table->size_m = Eigen::Vector2d(1.6, 1.2);
    for (int i = 0; i < 8; ++i) {
      Obstacle box;
      const double angle = i * M_PI / 4;
      box.box_size_m = Eigen::Vector3d(0.08, 0.3, 0.4);
      box.T_world_obstacle.translation() = Eigen::Vector3d(0.6 * std::cos(angle), 0.6 * std::sin(angle), 0.2);
      scene.obstacles.push_back(box);
    }
    a->set_scene(scene);
    return a;
  }();
  instances[model] = instance;
  return *instance;
}
SimArm& arm() { return make_arm("fcl"); }

std::vector<JointVector> samples() {
  Rng rng(11);
  auto u = [](Rng& r) { return uniform_real(r, -M_PI, M_PI); };
  std::vector<JointVector> qs;
  for (int i = 0; i < 4096; ++i) {
    JointVector q(6);
    for (int j = 0; j < 6; ++j) q[j] = u(rng);
    qs.push_back(q);
  }
  return qs;
}

void BM_InCollisionRandom(benchmark::State& state) {
  const auto qs = samples();
  std::size_t i = 0, hits = 0;
  for (auto _ : state) {
    hits += arm().in_collision(qs[i++ & 4095]);
  }
  state.counters["colliding_fraction"] = static_cast<double>(hits) / static_cast<double>(i);
}
BENCHMARK(BM_InCollisionRandom);

// Free configurations only: the full cost (no early exit), the planner's common case near a solution.
void BM_InCollisionFree(benchmark::State& state) {
  std::vector<JointVector> free;
  for (const auto& q : samples())
    if (!arm().in_collision(q)) free.push_back(q);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(arm().in_collision(free[i++ % free.size()]));
}
BENCHMARK(BM_InCollisionFree);

// The sphere model (conservative) and the hybrid (spheres, then FCL when they touch), on the same
// configurations that FCL finds free.
void BM_InCollisionFreeModel(benchmark::State& state, const char* model) {
  std::vector<JointVector> free;
  for (const auto& q : samples())
    if (!arm().in_collision(q)) free.push_back(q);
  SimArm& a = make_arm(model);
  std::size_t i = 0, rejected = 0;
  for (auto _ : state) rejected += a.in_collision(free[i++ % free.size()]);
  state.counters["rejected_free_fraction"] = static_cast<double>(rejected) / static_cast<double>(i);
}
BENCHMARK_CAPTURE(BM_InCollisionFreeModel, spheres, "spheres");
BENCHMARK_CAPTURE(BM_InCollisionFreeModel, spheres_fcl, "spheres_fcl");

// Random configurations (mostly colliding): for spheres_fcl the cost of confirming contacts.
void BM_InCollisionRandomModel(benchmark::State& state, const char* model) {
  const auto qs = samples();
  SimArm& a = make_arm(model);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(a.in_collision(qs[i++ & 4095]));
}
BENCHMARK_CAPTURE(BM_InCollisionRandomModel, spheres, "spheres");
BENCHMARK_CAPTURE(BM_InCollisionRandomModel, spheres_fcl, "spheres_fcl");

void BM_ForwardKinematics(benchmark::State& state) {
  const auto qs = samples();
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(arm().forward_kinematics(qs[i++ & 4095]));
}
BENCHMARK(BM_ForwardKinematics);

void BM_InverseKinematics(benchmark::State& state) {
  const auto qs = samples();
  std::size_t i = 0;
  for (auto _ : state) {
    const JointVector& q = qs[i++ & 4095];
    benchmark::DoNotOptimize(arm().inverse_kinematics(arm().forward_kinematics(q), q));
  }
}
BENCHMARK(BM_InverseKinematics);

}  // namespace
}  // namespace graspbench::sim_arm

BENCHMARK_MAIN();
