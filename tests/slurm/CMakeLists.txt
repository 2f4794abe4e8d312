# A real one-node Slurm (munged, slurmctld, slurmd of Debian's slurm-wlm and munge) runs a 4-task
# array of experiments/default.yaml through `graspbench slurm --submit`; the merged results must
# equal a local run (README.md). In the default set (`ctest -LE long`, what CI runs); label slurm.
# The script's own waits end well before TIMEOUT, so its trap always stops the daemons (CTest's
# timeout is a SIGKILL). Exit 77 (skipped) when not root and the packages are missing.
if(NOT TARGET graspbench_cli)
  return()
endif()
add_test(NAME slurm.array
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:graspbench_cli> ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm.array PROPERTIES LABELS slurm TIMEOUT 420 SKIP_RETURN_CODE 77
  RESOURCE_LOCK slurm_cluster)
