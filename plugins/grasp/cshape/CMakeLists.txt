# cshape: the C-shape grasp synthesiser of Lei et al. 2018 (docs/cshape.md).
# The algorithm is a static library (unit tests and the benchmark link it directly); the plugin
# MODULE is a thin entry. nanoflann (header-only, libnanoflann-dev) gives the kd-tree of Steps 2-3.
find_path(NANOFLANN_INCLUDE_DIR nanoflann.hpp REQUIRED)

add_library(cshape_core STATIC
  src/config.cpp
  src/geometry.cpp
  src/normals.cpp
  src/unseen.cpp
  src/synthesizer.cpp)
target_include_directories(cshape_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(cshape_core SYSTEM PRIVATE ${NANOFLANN_INCLUDE_DIR})
target_link_libraries(cshape_core PUBLIC graspbench)
target_compile_options(cshape_core PRIVATE ${GRASPBENCH_WARNINGS})
set_target_properties(cshape_core PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

graspbench_add_plugin(cshape SOURCES src/plugin.cpp LIBRARIES cshape_core)

# Analytic single-view clouds shared by the tests and the benchmark.
add_library(cshape_synthetic STATIC test/synthetic_clouds.cpp)
target_include_directories(cshape_synthetic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/test)
target_link_libraries(cshape_synthetic PUBLIC cshape_core)  # the C-shape dimensions of its test gripper
target_compile_options(cshape_synthetic PRIVATE ${GRASPBENCH_WARNINGS})
set_target_properties(cshape_synthetic PROPERTIES EXCLUDE_FROM_ALL ON)

graspbench_add_gtest(cshape_test
  SOURCES test/geometry_test.cpp test/synthesizer_test.cpp test/reach_test.cpp test/hold_test.cpp
  LIBRARIES cshape_core cshape_synthetic)
# Counts heap allocations in the per-candidate loop (replaces global operator new: own binary).
graspbench_add_gtest(cshape_alloc_test
  SOURCES test/alloc_test.cpp
  LIBRARIES cshape_core cshape_synthetic)

graspbench_add_benchmark(cshape_bench
  SOURCES bench/cshape_bench.cpp
  LIBRARIES cshape_core cshape_synthetic)
