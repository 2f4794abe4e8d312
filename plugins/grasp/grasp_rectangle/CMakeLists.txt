# grasp_rectangle: Lin, Wei and Fu 2014: depth-gradient features, oriented grasp rectangles scored by contact area under both jaws; top approach (docs/baselines.md).
graspbench_add_synthesizer(grasp_rectangle SOURCES src/grasp_rectangle.cpp)
