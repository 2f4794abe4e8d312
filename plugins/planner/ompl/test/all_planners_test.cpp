// Each of the paper's 23 planners (Table I) solves an open-space query on the test gantry.
// Planners that stop at their first solution run in the default test set; the anytime ones, which
// use their whole time limit, run in the `long` binary (GRASPBENCH_LONG_TESTS).
#include "ompl_planner.hpp"
#include "planner_factory.hpp"
#include "test_robot.hpp"

#include <gtest/gtest.h>

namespace graspbench::ompl_planner {
namespace {

class EachPlanner : public ::testing::TestWithParam<std::string> {};

TEST_P(EachPlanner, SolvesOpenSpaceQuery) {
  auto arm = test::make_robot();
  OmplPlannerConfig c;
  c.planner = GetParam();
  // OMPL's defaults: with Table II's range 0.3125, LazyPRM finds no path in 3 s even here (see
  // docs/planning.md); the benchmark runs Table II, this test checks every planner works.
  OmplPlanner planner(c);
  PlanRequest request{arm.get(), arm->home_configuration(), test::open_space_goal(), 10.0};
#ifdef GRASPBENCH_LONG_TESTS
  request.time_limit_s = 3.0;
#endif
  Rng rng(7);
  const PlanResult r = planner.plan(request, rng);
  ASSERT_EQ(r.status, PlanStatus::exact) << GetParam() << ": " << r.message;
  EXPECT_LT((r.path.waypoints.back() - request.goal).norm(), 1e-9);
  for (const auto& q : r.path.waypoints) EXPECT_FALSE(arm->in_collision(q));
}

#ifdef GRASPBENCH_LONG_TESTS
INSTANTIATE_TEST_SUITE_P(Anytime, EachPlanner,
                         ::testing::Values("RRTstar", "PRMstar", "LazyPRMstar", "SPARS", "SPARStwo", "LazyPRM",
                                           "PRM", "LBTRRT"));
#else
INSTANTIATE_TEST_SUITE_P(FirstSolution, EachPlanner,
                         ::testing::Values("SBL", "EST", "BiEST", "ProjEST", "KPIECE1", "BKPIECE1", "LBKPIECE1",
                                           "RRT", "RRTConnect", "PDST", "STRIDE", "FMT", "BFMT", "TRRT",
                                           "BiTRRT"));
#endif

}  // namespace
}  // namespace graspbench::ompl_planner
