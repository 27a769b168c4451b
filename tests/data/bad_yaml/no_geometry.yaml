# expect: {path}: missing field `opw_kinematics_geometric_parameters` at line 2 column 1
opw_kinematics_joint_offsets: [0, 0, 0, 0, 0, 0]
