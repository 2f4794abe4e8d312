# Cross-judge agreement (issue 14, docs/physics_check.md "Cross-judge agreement"): bullet_check and
# wrench_check judge the same 4 best grasps of every synthesiser in one run (the checker list),
# so both see bit-identical clouds and grasps. The default experiment's five objects x 10 poses;
# cshape with the Lacquey Fetch, top_down and principal_axis with the Franka-Hand-like jaw.
#   nice -n 5 build/bin/graspbench run experiments/judge_agreement.yaml --out results/judges --overwrite
#   python3 plugins/checker/wrench_check/tools/judge_agreement.py results/judges/results.jsonl
name: judge_agreement
description: "bullet_check vs wrench_check on the same grasps: cshape, top_down, principal_axis on five household objects"
seed: 2018
trials: 10
gripper: ../configs/grippers/lacquey_fetch.yaml
scenes:
  - {file: ../objects/scenes/table_single.yaml, object: ../objects/mug/object.yaml}
  - {file: ../objects/scenes/table_single.yaml, object: ../objects/can/object.yaml}
  - {file: ../objects/scenes/table_single.yaml, object: ../objects/bottle/object.yaml}
  - {file: ../objects/scenes/table_single.yaml, object: ../objects/spray_bottle/object.yaml}
  - {file: ../objects/scenes/table_single.yaml, object: ../objects/drill/object.yaml}
pipeline:
  sensor: {plugin: depth_camera}
  segmenter: {plugin: table_segmenter}
  grasp:
    - {plugin: cshape}
    - {plugin: top_down, gripper: ../configs/grippers/franka_hand_like.yaml}
    - {plugin: principal_axis, gripper: ../configs/grippers/franka_hand_like.yaml}
  checker:
    - {plugin: bullet_check, top_n: 4}
    - {plugin: wrench_check, top_n: 4}
limits: {stage_time_limit_s: 120}
