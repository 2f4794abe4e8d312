# bullet_check: physics grasp check (approach, close, lift, shake, hold) in Bullet 3.
# Bullet comes through pkg-config: Debian's find_package(Bullet) gives a relative include dir and
# lists BulletInverseDynamics; pkg-config `bullet` sets the matching precision flags (float build).
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)

add_library(bullet_check_core STATIC
  src/convex_decomposition.cpp
  src/bullet_checker.cpp
  src/rigid_gripper.cpp
  src/swept_clearance.cpp
  src/table_contact.cpp
  src/separated_pairs.cpp
  src/row_solver.cpp)
target_include_directories(bullet_check_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(bullet_check_core PUBLIC graspbench PkgConfig::BULLET)
target_compile_options(bullet_check_core PRIVATE ${GRASPBENCH_WARNINGS})
set_target_properties(bullet_check_core PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

graspbench_add_plugin(bullet_check SOURCES src/plugin.cpp LIBRARIES bullet_check_core)

graspbench_add_gtest(bullet_check_test
  SOURCES test/test_support.cpp test/convex_decomposition_test.cpp test/bullet_checker_test.cpp
          test/gripper_envelope_test.cpp test/swept_clearance_test.cpp test/rigid_gripper_test.cpp
          test/table_contact_test.cpp test/separated_pairs_test.cpp
          test/same_check_test.cpp test/row_solver_test.cpp
  LIBRARIES bullet_check_core)

graspbench_add_benchmark(bullet_check_bench
  SOURCES bench/bullet_check_bench.cpp test/test_support.cpp
  LIBRARIES bullet_check_core)

# `graspbench check` end to end (needs the CLI and this plugin built).
if(TARGET graspbench_cli)
  find_package(nlohmann_json 3 REQUIRED)
  graspbench_add_gtest(bullet_check_cli_test SOURCES test/check_cli_test.cpp LIBRARIES nlohmann_json::nlohmann_json)
  if(TARGET bullet_check_cli_test)
    add_dependencies(bullet_check_cli_test graspbench_cli graspbench_plugin_bullet_check)
  endif()
endif()
