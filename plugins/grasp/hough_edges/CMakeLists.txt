# hough_edges: Baumgartl and Henrich 2012: edges and Hough lines of the view, near-parallel edge pairs within the opening; top-down grasp (docs/baselines.md).
graspbench_add_synthesizer(hough_edges SOURCES src/hough_edges.cpp)
