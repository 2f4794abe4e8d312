# shape_primitives: Eppner and Brock 2013: RANSAC box, cylinder, disk and sphere; the best-supported primitive picks the pre-grasp (docs/baselines.md).
graspbench_add_synthesizer(shape_primitives SOURCES src/shape_primitives.cpp)
