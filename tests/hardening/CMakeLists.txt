# Issue 12's regression tests: bad inputs end in a clear error (exit 1 or 2, never a signal or a
# hang), broken plugins cannot take the host down, and no run loses or mixes data silently.
find_package(nlohmann_json 3 REQUIRED)
graspbench_add_gtest(hardening_test
  SOURCES test_inputs.cpp test_cloud_io.cpp test_plugin_probe.cpp test_outputs.cpp test_fuzz_replay.cpp ../framework/test_support.cpp
          ../fuzz/fuzz_inputs.cpp
  TIMEOUT 120)
target_include_directories(hardening_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../framework
                                                  ${CMAKE_CURRENT_SOURCE_DIR}/../fuzz
                                                  ${PROJECT_SOURCE_DIR}/framework/src)
target_link_libraries(hardening_test PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(hardening_test PRIVATE GRASPBENCH_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../fuzz")
add_dependencies(hardening_test graspbench_cli graspbench_plugin_misbehaving_synthesizer)
foreach(p pcd_file table_segmenter)
  if(TARGET graspbench_plugin_${p})
    add_dependencies(hardening_test graspbench_plugin_${p})
  endif()
endforeach()
