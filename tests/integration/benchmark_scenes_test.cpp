// The two benchmark scenes of experiments/ (after the paper's Fig. 15) are well posed, and the
// planners the paper singles out solve them reliably.
#include "ompl_planner.hpp"
#include "sim_arm.hpp"

#include <graspbench/rng.hpp>
#include <graspbench/planner_benchmark.hpp>

#include <gtest/gtest.h>

#include <random>

namespace graspbench::ompl_planner {
namespace {

struct Loaded {
  PlannerBenchmarkProblem problem;
  std::unique_ptr<sim_arm::SimArm> arm;
};

Loaded load(int which, const std::string& collision_model = "spheres_fcl") {
  Loaded l;
  l.problem = read_planner_benchmark_file(std::filesystem::path(GRASPBENCH_SOURCE_DIR) /
                                          ("experiments/planner_benchmark_" + std::to_string(which) + ".yaml"));
  sim_arm::SimArmConfig c;
  c.urdf_file = std::filesystem::path(GRASPBENCH_SOURCE_DIR) / "robots/ur5/ur5.urdf";
  c.sidecar = std::filesystem::path(GRASPBENCH_SOURCE_DIR) / "robots/ur5/ur5.yaml";
  c.collision_model = collision_model;
  l.arm = std::make_unique<sim_arm::SimArm>(c);
  prepare_robot(l.problem, *l.arm);
  return l;
}

class BenchmarkScene : public ::testing::TestWithParam<int> {};

TEST_P(BenchmarkScene, StartAndGoalFreeStraightLineCollides) {
  const Loaded l = load(GetParam());
  const ProblemCheck check = check_problem(l.problem, *l.arm, 0.01);
  EXPECT_TRUE(check.start_free);
  EXPECT_TRUE(check.goal_free);
  EXPECT_TRUE(check.straight_line_collides);
  EXPECT_GT(check.straight_line_colliding_fraction, 0.05) << "the obstacle should block a good part of the line";
  EXPECT_EQ(l.problem.runs, 30);
  EXPECT_EQ(l.problem.planners.size(), 23u);
}

// The default collision model (spheres_fcl) gives FCL's answers in the scenes the planners are
// timed on: 20k uniform configurations, 10k on segments through the obstacles, and pairs of
// configurations 1e-9 rad apart straddling FCL's contact boundary (where a conservative test that
// were not conservative would first show). The pure sphere model never clears an FCL collision.
TEST_P(BenchmarkScene, SpheresFclGivesFclAnswers) {
  const Loaded exact = load(GetParam(), "fcl");
  const Loaded hybrid = load(GetParam(), "spheres_fcl");
  const Loaded spheres = load(GetParam(), "spheres");
  const std::vector<JointLimit> limits = exact.arm->joint_limits();
  Rng rng(20181 + GetParam());
  auto uniform = [&] {
    JointVector q(6);
    for (int i = 0; i < 6; ++i) q[i] = uniform_real(rng, limits[i].lower, limits[i].upper);
    return q;
  };
  int colliding = 0, free = 0, mismatches = 0, boundaries = 0;
  int phase = 0;  // 0 uniform, 1 segments, 2 boundary pairs (for the failure message)
  auto compare = [&](const JointVector& q) {
    const bool e = exact.arm->in_collision(q);
    const bool h = hybrid.arm->in_collision(q);
    if (e) {
      EXPECT_TRUE(spheres.arm->in_collision(q)) << "spheres cleared an FCL collision at " << q.transpose();
    }
    if (e != h && ++mismatches <= 40) {
      std::string cs;
      for (auto& [x, y] : exact.arm->contacts(q)) cs += x + "/" + y + " ";
      ADD_FAILURE() << "fcl " << e << " vs spheres_fcl " << h << " (phase " << phase << ", FCL contacts: " << cs
                    << ") at " << q.transpose();
    }
    (e ? colliding : free)++;
    return e;
  };
  for (int k = 0; k < 20000; ++k) compare(uniform());
  // Segments from the start or goal to random configurations, 50 steps each; bisect every change
  // of FCL's answer to 1e-9 rad and compare both sides.
  phase = 1;
  for (int s = 0; s < 200; ++s) {
    const JointVector a = s % 2 ? exact.problem.start : exact.problem.goal, b = uniform();
    JointVector prev = a;
    bool prev_hit = compare(a);
    for (int t = 1; t <= 50; ++t) {
      const JointVector q = a + (b - a) * (t / 50.0);
      const bool hit = compare(q);
      if (hit != prev_hit) {
        JointVector lo = prev, hi = q;  // FCL: lo has prev_hit, hi has hit
        while ((hi - lo).norm() > 1e-9) {
          const JointVector mid = 0.5 * (lo + hi);
          (exact.arm->in_collision(mid) == prev_hit ? lo : hi) = mid;
        }
        phase = 2;
        compare(lo);
        compare(hi);
        phase = 1;
        ++boundaries;
      }
      prev = q;
      prev_hit = hit;
    }
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(colliding, 1000);
  EXPECT_GT(free, 1000);
  EXPECT_GT(boundaries, 100);
}

#ifdef GRASPBENCH_LONG_TESTS
// Paper section III-E: RRTConnect and BiTRRT are among the fastest and most reliable; here ≥ 95 %
// of 30 runs at 3 s (in-process runs; the sweep's isolation is tested elsewhere).
TEST_P(BenchmarkScene, RrtConnectAndBiTrrtSolveAtLeast95Percent) {
  const Loaded l = load(GetParam());
  for (const char* name : {"RRTConnect", "BiTRRT"}) {
    OmplPlannerConfig c;
    c.planner = name;
    c.planner_params = merge_planner_params(
        name, (std::filesystem::path(GRASPBENCH_SOURCE_DIR) / "configs/planners/paper_table2.yaml").string(), {});
    OmplPlanner planner(c);
    int solved = 0;
    for (int run = 0; run < 30; ++run) {
      Rng rng(1000 + run);
      const PlanResult r = planner.plan({l.arm.get(), l.problem.start, l.problem.goal, 3.0}, rng);
      if (r.status == PlanStatus::exact) {
        ++solved;
        for (const auto& q : r.path.waypoints) EXPECT_FALSE(l.arm->in_collision(q));
      }
    }
    EXPECT_GE(solved, 29) << name << " on benchmark " << GetParam();
  }
}
#endif

INSTANTIATE_TEST_SUITE_P(Benchmarks, BenchmarkScene, ::testing::Values(1, 2));

}  // namespace
}  // namespace graspbench::ompl_planner
