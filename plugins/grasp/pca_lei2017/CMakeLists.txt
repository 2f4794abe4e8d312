# pca_lei2017: Lei, Chen and Wisse 2017: PCA of the object cloud; approach along the third axis from the sensor side, close along the second (docs/baselines.md).
graspbench_add_synthesizer(pca_lei2017 SOURCES src/pca_lei2017.cpp)
