# top_down: Floor baseline: top-down above the centroid, closing across the narrowest horizontal extent (docs/baselines.md).
graspbench_add_synthesizer(top_down SOURCES src/top_down.cpp)
# Its test runs the grasp contract through the built plugin library too.
if(TARGET top_down_test)
  add_dependencies(top_down_test graspbench_plugin_top_down)
endif()
