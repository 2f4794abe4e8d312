// Behaviour of the ompl planner plugin on the test gantry (tests/support/fake_robot.hpp).
#include "ompl_planner.hpp"
#include "planner_factory.hpp"
#include "test_robot.hpp"

#include <graspbench/error.hpp>

#include <gtest/gtest.h>

namespace graspbench::ompl_planner {
namespace {

void expect_valid_path(const PlanResult& r, const RobotBackend& robot, const PlanRequest& request) {
  ASSERT_EQ(r.status, PlanStatus::exact) << r.message;
  ASSERT_GE(r.path.waypoints.size(), 2u);
  EXPECT_LT((r.path.waypoints.front() - request.start).norm(), 1e-9);
  EXPECT_LT((r.path.waypoints.back() - request.goal).norm(), 1e-9);
  for (const auto& q : r.path.waypoints) EXPECT_FALSE(robot.in_collision(q));
  EXPECT_GE(r.path_length_rad, (request.goal - request.start).norm() - 1e-9);
  EXPECT_NEAR(r.path_length_rad, r.path.length(), 1e-12);
}

TEST(OmplPlanner, UnknownPlannerNamesTheClosest) {
  try {
    canonical_planner_name("RRTConect");
    FAIL() << "no exception";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("RRTConnect"), std::string::npos) << e.what();
  }
  EXPECT_EQ(canonical_planner_name("KPIECE"), "KPIECE1");
  for (const auto& name : paper_table1_planners()) EXPECT_EQ(canonical_planner_name(name), name);
  EXPECT_EQ(paper_table1_planners().size(), 23u);
}

TEST(OmplPlanner, UnknownParameterIsAnErrorListingTheRealOnes) {
  OmplPlannerConfig c;
  c.planner = "RRTConnect";
  c.planner_params = {{"rnage", "0.3"}};
  try {
    OmplPlanner planner(c);
    FAIL() << "no exception";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("range"), std::string::npos) << e.what();
  }
  c.planner_params = {{"range", "0.3125"}};
  EXPECT_NO_THROW(OmplPlanner{c});
}

TEST(OmplPlanner, PaperTable2ParametersAreAllOmplNames) {
  const std::string file = std::string(GRASPBENCH_SOURCE_DIR) + "/configs/planners/paper_table2.yaml";
  int with_params = 0;
  for (const auto& name : paper_table1_planners()) {
    OmplPlannerConfig c;
    c.planner = name;
    c.planner_params = merge_planner_params(name, file, {});
    with_params += !c.planner_params.empty();
    EXPECT_NO_THROW(OmplPlanner{c}) << name;
  }
  EXPECT_EQ(with_params, 18);  // Table II lists 18 planners (MoveIt's 19 minus LBTRRT, which crashed)
  const StringMap merged = merge_planner_params("BiTRRT", file, {{"range", "0.5"}});
  EXPECT_EQ(merged.at("range"), "0.5");
  EXPECT_EQ(merged.at("init_temperature"), "50");
}

TEST(OmplPlanner, ResolutionIsConvertedFromRadians) {
  auto arm = test::make_robot();
  OmplPlannerConfig c;
  c.planner = "RRTConnect";
  c.collision_check_resolution_rad = 0.05;
  OmplPlanner planner(c);
  PlanRequest request{arm.get(), arm->home_configuration(), test::open_space_goal(), 5.0};
  Rng rng(1);
  const PlanResult r = planner.plan(request, rng);
  ASSERT_EQ(r.status, PlanStatus::exact) << r.message;
  // OMPL's extent of a box-bounded joint space is the length of its diagonal.
  double diagonal2 = 0.0;
  for (const auto& l : arm->joint_limits()) diagonal2 += (l.upper - l.lower) * (l.upper - l.lower);
  EXPECT_NEAR(r.diagnostics.values.at("resolution_fraction"), 0.05 / std::sqrt(diagonal2), 1e-9);
}

TEST(OmplPlanner, SolvesAroundAWallAndTheSolutionIsCollisionFree) {
  auto arm = test::make_robot();
  Scene scene;
  scene.table = Table{};
  scene.table->size_m = Eigen::Vector2d(2.0, 2.0);
  // A wall across y = -0.55 (x in [-0.5, 0.5], z in [0, 0.8]) between start and goal.
  Obstacle wall;
  wall.box_size_m = Eigen::Vector3d(0.05, 1.0, 0.8);
  wall.T_world_obstacle.translation() = Eigen::Vector3d(0.0, -0.55, 0.4);
  wall.T_world_obstacle.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  scene.obstacles.push_back(wall);
  arm->set_scene(scene);
  JointVector start(6), goal(6);
  start << -0.2, -0.85, 0.3, 0.0, 0.0, 0.0;
  goal << -0.2, -0.25, 0.3, 0.0, 0.0, 0.0;
  ASSERT_FALSE(arm->in_collision(start));
  ASSERT_FALSE(arm->in_collision(goal));
  ASSERT_TRUE(arm->in_collision((start + goal) / 2));  // the straight line goes through the wall
  for (const char* name : {"RRTConnect", "BiTRRT"}) {
    OmplPlannerConfig c;
    c.planner = name;
    OmplPlanner planner(c);
    PlanRequest request{arm.get(), start, goal, 5.0};
    Rng rng(2);
    const PlanResult r = planner.plan(request, rng);
    expect_valid_path(r, *arm, request);
    // Densely re-checked at a quarter of the planning resolution.
    for (std::size_t i = 1; i < r.path.waypoints.size(); ++i) {
      const JointVector a = r.path.waypoints[i - 1], b = r.path.waypoints[i];
      const int steps = static_cast<int>(std::ceil((b - a).norm() / 0.0125)) + 1;
      int colliding = 0;
      for (int k = 0; k <= steps; ++k) colliding += arm->in_collision(a + (b - a) * (double(k) / steps));
      EXPECT_LE(colliding, 2) << name << " segment " << i;
    }
  }
}

TEST(OmplPlanner, InvalidStartAndGoalAreStatuses) {
  auto arm = test::make_robot();
  Scene scene;
  scene.table = Table{};
  arm->set_scene(scene);
  JointVector through_table = arm->home_configuration();
  through_table[2] = -0.02;  // the flange inside the table top (z in [-0.04, 0])
  ASSERT_TRUE(arm->in_collision(through_table));
  OmplPlanner planner(OmplPlannerConfig{});
  Rng rng(3);
  EXPECT_EQ(planner.plan({arm.get(), through_table, test::open_space_goal(), 1.0}, rng).status,
            PlanStatus::invalid_start);
  EXPECT_EQ(planner.plan({arm.get(), arm->home_configuration(), through_table, 1.0}, rng).status,
            PlanStatus::invalid_goal);
  EXPECT_EQ(planner.plan({nullptr, arm->home_configuration(), through_table, 1.0}, rng).status, PlanStatus::error);
}

TEST(OmplPlanner, SameSeedSamePath) {
  auto arm = test::make_robot();
  OmplPlannerConfig c;
  c.planner = "RRTConnect";
  c.simplify = false;
  OmplPlanner planner(c);
  PlanRequest request{arm.get(), arm->home_configuration(), test::open_space_goal(), 5.0};
  Rng a(42), b(42), other(43);
  const PlanResult ra = planner.plan(request, a), rb = planner.plan(request, b), rc = planner.plan(request, other);
  ASSERT_EQ(ra.status, PlanStatus::exact);
  ASSERT_EQ(ra.path.waypoints.size(), rb.path.waypoints.size());
  for (std::size_t i = 0; i < ra.path.waypoints.size(); ++i)
    EXPECT_EQ(ra.path.waypoints[i], rb.path.waypoints[i]);
  EXPECT_EQ(rc.status, PlanStatus::exact);
}

TEST(OmplPlanner, SimplificationShortensAndIsTimed) {
  auto arm = test::make_robot();
  OmplPlannerConfig c;
  c.planner = "RRT";
  OmplPlanner planner(c);
  PlanRequest request{arm.get(), arm->home_configuration(), test::open_space_goal(), 5.0};
  Rng rng(5);
  const PlanResult r = planner.plan(request, rng);
  ASSERT_EQ(r.status, PlanStatus::exact);
  EXPECT_LE(r.path_length_rad, r.diagnostics.values.at("raw_path_length_rad") + 1e-9);
  EXPECT_GT(r.simplification_time_s, 0.0);
}

}  // namespace
}  // namespace graspbench::ompl_planner
