# Robotiq 2F-85 adaptive two-finger gripper: linkage fingers that pinch with parallel pads or wrap
# (encompassing grasp) around an object, hence under-actuated and modelled as a C-shape.
name: robotiq_2f85
type: under_actuated
provenance: >-
  Robotiq 2F-85. Published specification: 85 mm stroke, grip force 20-235 N, about 0.925 kg,
  base 75 mm in diameter. Estimates (from its drawings, not measured): pad width 22 mm,
  phalanx lengths 57 / 38 mm, r2 (opening + linkage thickness), housing 75 x 130 x 90 mm (the
  housing spans the linkage pivots on both sides of the closing axis), palm face 45 mm behind
  the C centre.
plugins:                   # read by the plugins named, not by the framework (docs/grippers.md)
  cshape: {r1_m: 0.0425, r2_m: 0.07, width_m: 0.022}   # r1: datasheet stroke / 2; r2, width: estimate
fingers:
  count: 2
  thickness_m: 0.018         # estimate
  width_m: 0.022             # estimate
  proximal_length_m: 0.057   # estimate
  distal_length_m: 0.038     # estimate
  max_opening_m: 0.085       # datasheet
  max_grip_force_n: 235      # datasheet maximum
palm: {size_m: [0.075, 0.13, 0.09], offset_m: 0.045}  # x: datasheet base diameter; y, z, offset: estimate
mass_kg: 0.925               # datasheet
mount: {xyz: [0.0, 0.0, 0.145], rpy: [0.0, 0.0, 0.0]}  # estimate
