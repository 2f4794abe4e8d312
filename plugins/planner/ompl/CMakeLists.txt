# ompl: any geometric planner of OMPL 1.5 by name, on a RobotBackend's joint space.
find_package(ompl REQUIRED)  # OMPL 1.5.2 sets only OMPL_INCLUDE_DIRS / OMPL_LIBRARIES

add_library(ompl_planner_core STATIC src/ompl_planner.cpp src/planner_factory.cpp)
target_include_directories(ompl_planner_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(ompl_planner_core SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
target_link_libraries(ompl_planner_core PUBLIC graspbench ${OMPL_LIBRARIES})
target_compile_options(ompl_planner_core PRIVATE ${GRASPBENCH_WARNINGS})
set_target_properties(ompl_planner_core PROPERTIES POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

graspbench_add_plugin(ompl SOURCES src/plugin.cpp LIBRARIES ompl_planner_core)

# Unit tests plan on the test-support gantry (tests/support), not on another plugin. tests/ is
# configured after plugins/, so the tests are defined at the end of the top-level directory.
# Runs with sim_arm's UR5 (grasp execution, the benchmark scenes, the planning benchmark) are
# integration tests: tests/integration.
set_property(GLOBAL PROPERTY OMPL_PLANNER_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
function(ompl_planner_add_tests)
  get_property(dir GLOBAL PROPERTY OMPL_PLANNER_SOURCE_DIR)
  if(NOT TARGET graspbench_test_support)
    return()
  endif()
  graspbench_add_gtest(ompl_planner_test SOURCES ${dir}/test/ompl_planner_test.cpp ${dir}/test/all_planners_test.cpp
    LIBRARIES ompl_planner_core graspbench_test_support)
  graspbench_add_gtest(ompl_planner_long_test SOURCES ${dir}/test/all_planners_test.cpp
    LIBRARIES ompl_planner_core graspbench_test_support LABELS long TIMEOUT 1800)
  if(TARGET ompl_planner_long_test)
    target_compile_definitions(ompl_planner_long_test PRIVATE GRASPBENCH_LONG_TESTS=1)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL ompl_planner_add_tests)
