# Planner benchmark 2 (after Fig. 15(b) of Lei et al. 2018): a long motion around obstacles.
# The UR5 with the Lacquey Fetch stands on the table (base frame = world, table top at z = 0; with
# q1 = 0 the arm points along -x). It starts low behind itself (+x), fingers down between two boxes, and must end low in
# front (-x), reaching down beside an object on the far side of a wall: a ~180 degree swing of the
# base joint around a tall screen on one side and over a shelf on the other. The straight
# joint-space line between start and goal collides (checked by
# plugins/planner/ompl/test/benchmark_scenes_test.cpp).
# Run: graspbench bench planners experiments/planner_benchmark_2.yaml   (docs/planning.md)
kind: planner_benchmark
name: planner_benchmark_2
description: "Long motion around obstacles (paper Fig. 15(b), Table IV): 23 OMPL planners, 30 runs, 3 s and 10 s"
seed: 2018
runs: 30
time_limits_s: [3, 10]
gripper: ../configs/grippers/lacquey_fetch.yaml   # mounted on the flange (Fig. 15 shows the arm with its gripper)
robot:
  plugin: sim_arm
  params: {urdf: robots/ur5/ur5.urdf, planning_joint_limit_rad: 3.141592653589793}
planner:
  plugin: ompl
  entry_param: planner   # each name in `planners:` sets ompl's `planner` parameter
  params:
    planner_config: configs/planners/paper_table2.yaml
    # MoveIt!'s longest_valid_segment_fraction 0.005 (the paper, section III-D) of this space's
    # extent (6 joints in +-pi: 15.39 rad) is 0.077 rad.
    collision_check_resolution_rad: 0.077
    simplify: true
planners: [SBL, EST, BiEST, ProjEST, KPIECE1, BKPIECE1, LBKPIECE1, RRT, RRTConnect, PDST, STRIDE, PRM,
           LazyPRM, RRTstar, PRMstar, LazyPRMstar, FMT, BFMT, LBTRRT, TRRT, BiTRRT, SPARS, SPARStwo]
scene:
  robot_base: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
  table: {pose: {xyz: [0, 0, 0], rpy: [0, 0, 0]}, size_m: [2.0, 1.6], thickness_m: 0.04}
  obstacles:
    - {name: screen,      pose: {xyz: [0.0, -0.55, 0.55], rpy: [0, 0, 0]},  size_m: [1.0, 0.04, 1.10]}
    - {name: shelf,       pose: {xyz: [0.0, 0.50, 0.30], rpy: [0, 0, 0]},   size_m: [0.70, 0.30, 0.60]}
    - {name: start_box_a, pose: {xyz: [0.50, 0.16, 0.10], rpy: [0, 0, 0]},  size_m: [0.12, 0.08, 0.20]}
    - {name: start_box_b, pose: {xyz: [0.50, -0.16, 0.10], rpy: [0, 0, 0]}, size_m: [0.12, 0.08, 0.20]}
    - {name: wall,        pose: {xyz: [-0.42, 0.0, 0.16], rpy: [0, 0, 0]},  size_m: [0.04, 0.50, 0.32]}
    - {name: object,      pose: {xyz: [-0.62, 0.0, 0.06], rpy: [0, 0, 0]},  size_m: [0.06, 0.06, 0.12]}
start: [2.92152, -1.42121, 1.99255, -2.14214, -1.5708, 1.35072]
goal: [-0.176971, -1.2502, 1.48225, -1.80284, -1.5708, -1.74777]
