# Robotiq 3-Finger Adaptive Robot Gripper (Fig. 1(a) of Lei et al. 2018), basic (cylindrical) mode:
# two fingers side by side on one side, one opposite, seen as one C-shape in the YOZ plane.
name: robotiq_3f
type: under_actuated
provenance: >-
  Robotiq 3-Finger Adaptive Gripper. Published specification: opening up to 155 mm, about
  2.3 kg, fingertip force of the order of 15-60 N. Estimates from its manual's drawings, not
  measured: phalanges 57 / 38 / 33 mm, modelled as two (the proximal, and the medial and distal
  together, 71 mm); finger thickness; r2; the span of the two side-by-side fingers (85 mm); the
  palm (150 x 200 x 100 mm, spanning the finger hinges at y = +-90 mm). C-shape: r1 = half the
  155 mm opening.
plugins:                   # read by the plugins named, not by the framework (docs/grippers.md)
  cshape: {r1_m: 0.0775, r2_m: 0.11, width_m: 0.085}   # r1: datasheet; r2, width: estimate
fingers:
  count: 3
  thickness_m: 0.025         # estimate
  width_m: 0.085             # estimate (two fingers side by side)
  proximal_length_m: 0.057   # estimate
  distal_length_m: 0.071     # estimate: medial 38 + distal 33 mm
  max_opening_m: 0.155       # datasheet
  max_grip_force_n: 60       # datasheet (upper fingertip force)
palm: {size_m: [0.15, 0.2, 0.10], offset_m: 0.08}     # estimate
mass_kg: 2.3                 # datasheet
mount: {xyz: [0.0, 0.0, 0.18], rpy: [0.0, 0.0, 0.0]}  # estimate
