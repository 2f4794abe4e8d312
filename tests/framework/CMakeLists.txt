# Framework unit and integration tests. The runner tests use the test-only plugins in
find_package(nlohmann_json 3 REQUIRED)
# tests/plugins and the in-tree pcd_file / table_segmenter / depth_camera plugins.
graspbench_add_gtest(framework_test
  SOURCES test_config.cpp test_registry.cpp test_worker.cpp test_runner.cpp test_cli.cpp test_hull.cpp test_io.cpp test_rng.cpp test_support.cpp)
target_link_libraries(framework_test PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(framework_test graspbench_cli graspbench_plugin_misbehaving_synthesizer graspbench_plugin_wrong_abi
                 graspbench_plugin_prepare_probe_checker)
foreach(p pcd_file table_segmenter depth_camera)
  if(TARGET graspbench_plugin_${p})
    add_dependencies(framework_test graspbench_plugin_${p})
  endif()
endforeach()
