<?xml version="1.0"?>
<!-- FANUC M-20iA, in the layout of ROS-Industrial fanuc's m20ia_macro.xacro (written for ikpath's tests) -->
<robot name="fanuc_m20ia">
  <link name="base_link"/>
  <link name="link_1"/>
  <link name="link_2"/>
  <link name="link_3"/>
  <link name="link_4"/>
  <link name="link_5"/>
  <link name="link_6"/>
  <link name="flange"/>
  <link name="tool0"/>
  <joint name="joint_1" type="revolute">
    <origin xyz="0 0 0.525" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="link_1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.967060" upper="2.967060" effort="0" velocity="3.403392"/>
  </joint>
  <joint name="joint_2" type="revolute">
    <origin xyz="0.15 0 0" rpy="0 0 0"/>
    <parent link="link_1"/>
    <child link="link_2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.745329" upper="2.792527" effort="0" velocity="3.054326"/>
  </joint>
  <joint name="joint_3" type="revolute">
    <origin xyz="0 0 0.79" rpy="0 0 0"/>
    <parent link="link_2"/>
    <child link="link_3"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-3.228859" upper="4.766843" effort="0" velocity="3.141593"/>
  </joint>
  <joint name="joint_4" type="revolute">
    <origin xyz="0 0 0.25" rpy="0 0 0"/>
    <parent link="link_3"/>
    <child link="link_4"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-3.490658" upper="3.490658" effort="0" velocity="6.283185"/>
  </joint>
  <joint name="joint_5" type="revolute">
    <origin xyz="0.835 0 0" rpy="0 0 0"/>
    <parent link="link_4"/>
    <child link="link_5"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.443461" upper="2.443461" effort="0" velocity="6.283185"/>
  </joint>
  <joint name="joint_6" type="revolute">
    <origin xyz="0.1 0 0" rpy="0 0 0"/>
    <parent link="link_5"/>
    <child link="link_6"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-4.712389" upper="4.712389" effort="0" velocity="9.599311"/>
  </joint>
  <joint name="joint_6-flange" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="link_6"/>
    <child link="flange"/>
  </joint>
  <joint name="flange-tool0" type="fixed">
    <origin xyz="0 0 0" rpy="3.141592653589793 -1.5707963267948966 0"/>
    <parent link="flange"/>
    <child link="tool0"/>
  </joint>
</robot>
