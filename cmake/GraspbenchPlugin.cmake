# graspbench_add_plugin(<name> SOURCES <files...> [LIBRARIES <libs...>])
# Builds one plugin as a MODULE library with hidden visibility, linked only to the
# framework's public target, into ${GRASPBENCH_PLUGIN_OUTPUT_DIR}.
function(graspbench_add_plugin name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  set(target graspbench_plugin_${name})
  add_library(${target} MODULE ${ARG_SOURCES})
  if(TARGET graspbench::graspbench)
    target_link_libraries(${target} PRIVATE graspbench::graspbench ${ARG_LIBRARIES})
  else()
    target_link_libraries(${target} PRIVATE graspbench ${ARG_LIBRARIES})
  endif()
  target_compile_options(${target} PRIVATE ${GRASPBENCH_WARNINGS})
  set_target_properties(${target} PROPERTIES
    OUTPUT_NAME ${name}
    PREFIX "libgraspbench_"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY ${GRASPBENCH_PLUGIN_OUTPUT_DIR})
  if(GRASPBENCH_REGISTER_CONFORMANCE)
    add_test(NAME conformance.${name}
      COMMAND graspbench_cli conformance $<TARGET_FILE:${target}>)
    set_tests_properties(conformance.${name} PROPERTIES LABELS conformance TIMEOUT 300)
  endif()
  if(GRASPBENCH_PLUGIN_INSTALL_DIR)
    install(TARGETS ${target} LIBRARY DESTINATION ${GRASPBENCH_PLUGIN_INSTALL_DIR})
  endif()
endfunction()

# graspbench_add_synthesizer(<name> SOURCES <algorithm sources...> [LIBRARIES <libs...>])
# A grasp synthesiser written as a free function over its Config (graspbench/synthesizer_plugin.hpp):
# the algorithm as the static library <name>_core (include/ public; its unit tests and benchmark
# link it directly), the plugin MODULE from src/plugin.cpp, and, where they exist and the test
# functions are defined, test/<name>_test.cpp (CTest names `<name>.<Suite>.<Test>`) and
# bench/<name>_bench.cpp.
function(graspbench_add_synthesizer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  set(core ${name}_core)
  add_library(${core} STATIC ${ARG_SOURCES})
  target_include_directories(${core} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  if(TARGET graspbench::graspbench)
    target_link_libraries(${core} PUBLIC graspbench::graspbench ${ARG_LIBRARIES})
  else()
    target_link_libraries(${core} PUBLIC graspbench ${ARG_LIBRARIES})
  endif()
  target_compile_options(${core} PRIVATE ${GRASPBENCH_WARNINGS})
  set_target_properties(${core} PROPERTIES
    POSITION_INDEPENDENT_CODE ON
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  graspbench_add_plugin(${name} SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/plugin.cpp LIBRARIES ${core})
  set(test_source ${CMAKE_CURRENT_SOURCE_DIR}/test/${name}_test.cpp)
  if(COMMAND graspbench_add_gtest AND EXISTS ${test_source})
    graspbench_add_gtest(${name}_test SOURCES ${test_source} LIBRARIES ${core} TEST_PREFIX ${name}. NAMED_PARAMS)
  endif()
  set(bench_source ${CMAKE_CURRENT_SOURCE_DIR}/bench/${name}_bench.cpp)
  if(COMMAND graspbench_add_benchmark AND EXISTS ${bench_source})
    graspbench_add_benchmark(${name}_bench SOURCES ${bench_source} LIBRARIES ${core})
  endif()
endfunction()
