# Head-to-head of issue 11 (docs/baselines.md): the seven parallel-jaw baselines with the
# Franka-Hand-like gripper, and the C-shape (Lei et al. 2018) with the Lacquey Fetch and the
# Robotiq 3F, on every shipped object x 10 random poses (random yaw and shift, drawn from the
# trial's seed) in the open table scene and the two enclosed ones (shelf, fridge). All grasp
# stages of a trial see the same cloud. bullet_check judges the best 5 grasps of every stage:
# check_success is the top-1 outcome; docs/baselines.md also counts "any of the top 5".
#
# Run:
#   graspbench run experiments/compare_grasping.yaml
# The table in docs/baselines.md is this file at 2 poses (10 take ~30 min without --jobs):
#   nice -n 5 graspbench run experiments/compare_grasping.yaml --trials 2 --out results/compare_grasping_t2
#   python3 experiments/compare_grasping_table.py results/compare_grasping_t2/results.jsonl
kind: grasp_experiment
name: compare_grasping
description: "7 parallel-jaw baselines vs cshape (Lacquey Fetch, Robotiq 3F): 17 objects x 10 poses x table/shelf/fridge, physics top 1 and top 5"
seed: 2026
trials: 10
gripper: ../configs/grippers/franka_hand_like.yaml
scenes:
  - {file: ../objects/scenes/table_single.yaml, object: ../objects/apple/object.yaml}
  - {file: ../objects/scenes/table_single.yaml, object: ../objects/banana/object.yaml}
  - {file: ../objects/scenes/table_single.yaml, object: ../objects/bottle/object.yaml}
  - {file: ../objects/scenes/table_single.yaml, object: ../objects/bowl/object.yaml}
  - {file: ../objects/scenes/table_single.yaml, object: ../objects/box/object.yaml}
  - {file: ../objects/scenes/table_single.yaml, object: ../objects/can/object.yaml}
  - {file: ../objects/scenes/table_single.yaml, object: ../objects/cereal_box/object.yaml}
  - {file: ../objects/scenes/table_single.yaml, object: ../objects/chips_can/object.yaml}
  - {file: ../objects/scenes/table_single.yaml, object: ../objects/coffee_jar/object.yaml}
  - {file: ../objects/scenes/table_single.yaml, object: ../objects/cylinder/object.yaml}
  - {file: ../objects/scenes/table_single.yaml, object: ../objects/drill/object.yaml}
  - {file: ../objects/scenes/table_single.yaml, object: ../objects/mug/object.yaml}
  - {file: ../objects/scenes/table_single.yaml, object: ../objects/paper_cup/object.yaml}
  - {file: ../objects/scenes/table_single.yaml, object: ../objects/sphere/object.yaml}
  - {file: ../objects/scenes/table_single.yaml, object: ../objects/spray_bottle/object.yaml}
  - {file: ../objects/scenes/table_single.yaml, object: ../objects/tape_roll/object.yaml}
  - {file: ../objects/scenes/table_single.yaml, object: ../objects/wine_glass/object.yaml}
  - {file: ../objects/scenes/shelf.yaml, object: ../objects/apple/object.yaml}
  - {file: ../objects/scenes/shelf.yaml, object: ../objects/banana/object.yaml}
  - {file: ../objects/scenes/shelf.yaml, object: ../objects/bottle/object.yaml}
  - {file: ../objects/scenes/shelf.yaml, object: ../objects/bowl/object.yaml}
  - {file: ../objects/scenes/shelf.yaml, object: ../objects/box/object.yaml}
  - {file: ../objects/scenes/shelf.yaml, object: ../objects/can/object.yaml}
  - {file: ../objects/scenes/shelf.yaml, object: ../objects/cereal_box/object.yaml}
  - {file: ../objects/scenes/shelf.yaml, object: ../objects/chips_can/object.yaml}
  - {file: ../objects/scenes/shelf.yaml, object: ../objects/coffee_jar/object.yaml}
  - {file: ../objects/scenes/shelf.yaml, object: ../objects/cylinder/object.yaml}
  - {file: ../objects/scenes/shelf.yaml, object: ../objects/drill/object.yaml}
  - {file: ../objects/scenes/shelf.yaml, object: ../objects/mug/object.yaml}
  - {file: ../objects/scenes/shelf.yaml, object: ../objects/paper_cup/object.yaml}
  - {file: ../objects/scenes/shelf.yaml, object: ../objects/sphere/object.yaml}
  - {file: ../objects/scenes/shelf.yaml, object: ../objects/spray_bottle/object.yaml}
  - {file: ../objects/scenes/shelf.yaml, object: ../objects/tape_roll/object.yaml}
  - {file: ../objects/scenes/shelf.yaml, object: ../objects/wine_glass/object.yaml}
  - {file: ../objects/scenes/fridge.yaml, object: ../objects/apple/object.yaml}
  - {file: ../objects/scenes/fridge.yaml, object: ../objects/banana/object.yaml}
  - {file: ../objects/scenes/fridge.yaml, object: ../objects/bottle/object.yaml}
  - {file: ../objects/scenes/fridge.yaml, object: ../objects/bowl/object.yaml}
  - {file: ../objects/scenes/fridge.yaml, object: ../objects/box/object.yaml}
  - {file: ../objects/scenes/fridge.yaml, object: ../objects/can/object.yaml}
  - {file: ../objects/scenes/fridge.yaml, object: ../objects/cereal_box/object.yaml}
  - {file: ../objects/scenes/fridge.yaml, object: ../objects/chips_can/object.yaml}
  - {file: ../objects/scenes/fridge.yaml, object: ../objects/coffee_jar/object.yaml}
  - {file: ../objects/scenes/fridge.yaml, object: ../objects/cylinder/object.yaml}
  - {file: ../objects/scenes/fridge.yaml, object: ../objects/drill/object.yaml}
  - {file: ../objects/scenes/fridge.yaml, object: ../objects/mug/object.yaml}
  - {file: ../objects/scenes/fridge.yaml, object: ../objects/paper_cup/object.yaml}
  - {file: ../objects/scenes/fridge.yaml, object: ../objects/sphere/object.yaml}
  - {file: ../objects/scenes/fridge.yaml, object: ../objects/spray_bottle/object.yaml}
  - {file: ../objects/scenes/fridge.yaml, object: ../objects/tape_roll/object.yaml}
  - {file: ../objects/scenes/fridge.yaml, object: ../objects/wine_glass/object.yaml}
pipeline:
  sensor: {plugin: depth_camera}
  segmenter: {plugin: table_segmenter}
  grasp:
    - {plugin: top_down}
    - {plugin: principal_axis}
    - {plugin: pca_lei2017}
    - {plugin: shape_primitives}
    - {plugin: grasp_rectangle}
    - {plugin: hough_edges}
    - {plugin: gpd_geometric}
    - {plugin: cshape, label: cshape_fetch, gripper: ../configs/grippers/lacquey_fetch.yaml}
    - {plugin: cshape, label: cshape_3f, gripper: ../configs/grippers/robotiq_3f.yaml}
  checker: {plugin: bullet_check, top_n: 5}
limits: {stage_time_limit_s: 60}
