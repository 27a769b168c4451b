# Staubli TX40 (b != 0), block sequences, a flow mapping, rad() with pi, and rs-opw-kinematics' dof.
opw_kinematics_geometric_parameters: {a1: 0.0, a2: 0.0, b: 0.035, c1: 0.320, c2: 0.225, c3: 0.225, c4: 0.065}
opw_kinematics_joint_offsets:
  - 0
  - 0
  - rad(-pi/2)
  - 0
  - 0
  - 0
dof: 6
