# gpd_geometric: ten Pas and Platt 2015 / GPD geometric stage: sampled local frames, hand orientations x finger placements, antipodal labels; no classifier (docs/baselines.md).
graspbench_add_synthesizer(gpd_geometric SOURCES src/gpd_geometric.cpp)
