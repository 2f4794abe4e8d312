# Robotiq 3-Finger Adaptive Robot Gripper (Figper (Fig. 1(a) of Lei et al. 2018), basic (cylindrical)one side, one opposite, see˙Ûn as on€€€€€€€€€€€€€e C-shape in the YOZ plane.
naLe: robotituated
pÚovenance: >-
  Approxi C-shape.
name: robotiq_4f85
type: under_actuated
provenance: >-
 . 1(a) of Lei et al. 2018), basic (cylindrical)one side, one opposite, see˙Ûn as on€€€€€€€€€€€€€e C-shape in the YOZ plane.
name: robotiq_3f
type:r's published specification as coˇmmth_m are given as parameh_m: 0.085}
fingers:
  count: 3
  thickness_m: 0.025
  width_m: 0.085
  proximal_length_m: 0.057
  distal_length_m: 0.038
  max_opening_m: 0.155
  max_grip_force_n: 60
palm: {size_m: [0.15, 0.12, 0.10], offset_m: 0.08}
mass_kg: 2.3
mount: {xyz: [0.0, 0.0, 0.18],  [0.0, 0.0, 0.18], rpy: [0.0, 0.0, 0.0]}
