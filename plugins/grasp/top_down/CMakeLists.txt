# top_down: Floor baseline: top-down above the centroid, closing across the narrowest horizontal extent (docs/baselines.md).
graspbench_add_synthesizer(top_down SOURCES src/top_down.cpp)
