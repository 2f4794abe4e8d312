# Test and benchmark helpers for in-tree code.
#
# graspbench_add_gtest(<name> SOURCES <files...> [LIBRARIES <libs...>] [LABELS <labels...>]
#                      [TIMEOUT <s>] [TEST_PREFIX <prefix>] [NAMED_PARAMS])
#   A GoogleTest executable under build/tests/, registered with CTest as one test per TEST(),
#   each named <prefix><Suite>.<Test> (a plugin's tests: `<plugin>.`, so `ctest -R <plugin>`).
#   NAMED_PARAMS: the TEST_P instantiations name their parameters (grasp_contract.hpp), so the
#   CTest name is the GoogleTest one, without the printed value.
#   Label slow tests "long": the default test set (`ctest -LE long`) must stay fast.
# graspbench_add_benchmark(<name> SOURCES <files...> [LIBRARIES <libs...>])
#   A Google Benchmark executable under build/bench/.
find_package(GTest REQUIRED)
include(GoogleTest)

function(graspbench_add_gtest name)
  cmake_parse_arguments(ARG "NAMED_PARAMS" "TIMEOUT;TEST_PREFIX" "SOURCES;LIBRARIES;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE graspbench GTest::gtest GTest::gtest_main ${ARG_LIBRARIES})
  target_compile_options(${name} PRIVATE ${GRASPBENCH_WARNINGS})
  target_compile_definitions(${name} PRIVATE
    GRASPBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    GRASPBENCH_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  set(props TIMEOUT ${ARG_TIMEOUT} ENVIRONMENT "GRASPBENCH_PLUGIN_PATH=${PROJECT_BINARY_DIR}/tests/plugins")
  if(ARG_LABELS)
    list(APPEND props LABELS "${ARG_LABELS}")
  endif()
  set(pretty)
  if(ARG_NAMED_PARAMS)
    set(pretty NO_PRETTY_VALUES)
  endif()
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_BINARY_DIR} DISCOVERY_TIMEOUT 60
    TEST_PREFIX "${ARG_TEST_PREFIX}" ${pretty} PROPERTIES ${props})
endfunction()

find_package(benchmark QUIET)
function(graspbench_add_benchmark name)
  if(NOT GRASPBENCH_BUILD_BENCHMARKS OR NOT benchmark_FOUND)
    return()
  endif()
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE graspbench benchmark::benchmark ${ARG_LIBRARIES})
  target_compile_options(${name} PRIVATE ${GRASPBENCH_WARNINGS})
  target_compile_definitions(${name} PRIVATE GRASPBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endfunction()
