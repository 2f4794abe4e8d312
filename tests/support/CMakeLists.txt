# Test support shared by framework and plugin tests: fake plugins that stand in for real ones, so
# a plugin's tests never link another plugin (ompl's tests plan on GantryRobot, not sim_arm).
add_library(graspbench_test_support STATIC fake_robot.cpp)
target_include_directories(graspbench_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(graspbench_test_support PUBLIC graspbench)
target_compile_options(graspbench_test_support PRIVATE ${GRASPBENCH_WARNINGS})
set_target_properties(graspbench_test_support PROPERTIES POSITION_INDEPENDENT_CODE ON)
