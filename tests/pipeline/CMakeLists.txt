# The pipeline module on the shipped plugins: several checkers on the same grasps, stream names,
# perception once per trial, --jobs determinism, replay, resume refusal. Uses the in-tree
# depth_camera, table_segmenter, cshape and bullet_check plugins; skipped when one is not built.
find_package(nlohmann_json 3 REQUIRED)
set(needed depth_camera table_segmenter cshape bullet_check)
set(have_all ON)
foreach(p ${needed})
  if(NOT TARGET graspbench_plugin_${p})
    set(have_all OFF)
  endif()
endforeach()
if(have_all)
  graspbench_add_gtest(pipeline_test
    SOURCES pipeline_test.cpp ${PROJECT_SOURCE_DIR}/tests/framework/test_support.cpp
    TIMEOUT 600)
  target_include_directories(pipeline_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/framework)
  target_link_libraries(pipeline_test PRIVATE nlohmann_json::nlohmann_json)
  add_dependencies(pipeline_test graspbench_cli graspbench_plugin_misbehaving_synthesizer)
  foreach(p ${needed})
    add_dependencies(pipeline_test graspbench_plugin_${p})
  endforeach()
  # Every record of the shipped default experiment replays bit for bit from its folder.
  add_test(NAME pipeline.replay_default
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/replay_default.sh $<TARGET_FILE:graspbench_cli> ${PROJECT_SOURCE_DIR})
  set_tests_properties(pipeline.replay_default PROPERTIES TIMEOUT 600)
  # The scripts of `graspbench slurm`, run by hand as Slurm would: shards merge to the local run.
  add_test(NAME pipeline.shard_scripts
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/shard_scripts.sh $<TARGET_FILE:graspbench_cli> ${PROJECT_SOURCE_DIR})
  set_tests_properties(pipeline.shard_scripts PROPERTIES TIMEOUT 600)
endif()
