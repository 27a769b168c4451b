# expect: {path}: 
opw_kinematics_geometric_parameters:
  a1: 0.15
  a2: -0.10
  b: 0.0
  c1: 0.525
  c2: "0.77
  c3: 0.74
  c4: 0.10
opw_kinematics_joint_offsets: [0, 0, deg(-90), 0, 0, deg(180)]
opw_kinematics_joint_sign_corrections: [1, 1, -1, -1, -1, -1]
