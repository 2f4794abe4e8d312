# A Franka-Hand-like parallel-jaw gripper, for the parallel-jaw baselines and the physics check.
# No plugins.cshape section: the C-shape synthesiser reports it cannot use this gripper unless r1_m/r2_m/
# width_m are given as parameters. Every number below says where it comes from.
name: franka_hand_like
type: parallel_jaw
provenance: >-
  Franka Emika Hand. Published specification: 80 mm maximum opening (2 x 40 mm finger travel),
  70 N continuous grip force (140 N peak), about 0.73 kg, TCP 103.4 mm from the flange.
  franka_description (hand and finger URDF/xacro): finger joints 58.4 mm from the flange, so the
  palm face is 45 mm behind the TCP; the fingertip pad collision box is 17.5 mm wide x 15.2 mm
  thick x 18.5 mm long, centred on the TCP, so a finger reaches 54.5 mm below the palm face; the
  hand body's collision capsules run along the closing axis (radius 40 mm, 100 mm long), i.e. the
  housing is long along the closing axis and thin across it. Estimates: the housing box
  (60 x 200 x 58.4 mm); the finger modelled as one pad over its whole 54.5 mm (the real upper
  finger is set back about 11 mm outward). Not the product's CAD.
fingers:
  count: 2
  thickness_m: 0.0152         # pad box, franka_description
  width_m: 0.0175             # pad width along x_G, franka_description
  depth_m: 0.0545             # finger base (palm face) to fingertip, franka_description
  max_opening_m: 0.08         # datasheet
  max_grip_force_n: 70        # datasheet, continuous
# Housing: x_G (across the closing axis) 60 mm (estimate), y_G (closing axis) 200 mm (estimate,
# capsule envelope 180 mm), z_G 58.4 mm (flange to finger joints, franka_description).
palm: {size_m: [0.06, 0.2, 0.0584], offset_m: 0.045}
mass_kg: 0.73                 # datasheet
mount: {xyz: [0.0, 0.0, 0.1034], rpy: [0.0, 0.0, -0.7853981633974483]}   # franka_description TCP
