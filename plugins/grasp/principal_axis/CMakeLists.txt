# principal_axis: Suzuki and Oka 2016: depth-image object region, centroid and principal axis; top-down grasp across the axis (docs/baselines.md).
graspbench_add_synthesizer(principal_axis SOURCES src/principal_axis.cpp)
