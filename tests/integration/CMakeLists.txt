# Integration tests: the framework with several plugins together (sim_arm's UR5 planned by ompl).
# Only tests link two plugins' libraries; the plugins themselves never depend on one another.
if(NOT TARGET sim_arm_core OR NOT TARGET ompl_planner_core)
  return()
endif()
graspbench_add_gtest(integration_test SOURCES grasp_execution_test.cpp benchmark_scenes_test.cpp
  LIBRARIES ompl_planner_core sim_arm_core)
graspbench_add_gtest(integration_long_test SOURCES benchmark_scenes_test.cpp
  LIBRARIES ompl_planner_core sim_arm_core LABELS long TIMEOUT 1800)
if(TARGET integration_long_test)
  target_compile_definitions(integration_long_test PRIVATE GRASPBENCH_LONG_TESTS=1)
endif()
graspbench_add_benchmark(ompl_planner_bench SOURCES ompl_sim_arm_bench.cpp LIBRARIES ompl_planner_core sim_arm_core)
