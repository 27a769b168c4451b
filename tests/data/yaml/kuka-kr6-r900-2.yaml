# KUKA KR 6 R900-2 in the form of ROS-Industrial's config/opw_parameters_*.yaml (4-space indent,
# rosparam's deg()), written for ikpath's tests from the arm's public OPW parameters.
opw_kinematics_geometric_parameters:
    a1:  0.025
    a2:  -0.025
    b:   0.000
    c1:  0.400
    c2:  0.455
    c3:  0.420
    c4:  0.090
opw_kinematics_joint_offsets: [0.0, deg(-90.0), 0.0, 0.0, 0.0, 0.0]
opw_kinematics_joint_sign_corrections: [-1, 1, 1, -1, 1, -1]
