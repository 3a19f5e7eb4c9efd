<?xml version="1.0"?>
<robot name="tilted test">
  <link name="base"/>
  <link name="l1"><inertial><origin xyz="0.1 0.02 0" rpy="0.2 0 0.1"/><mass value="2.0"/>
    <inertia ixx="0.02" ixy="0.001" ixz="0" iyy="0.03" iyz="0" izz="0.025"/></inertial></link>
  <link name="massless"/>
  <link name="l2"/>
  <link name="tool"><inertial><origin xyz="0 0 0.1" rpy="0 0 0"/><mass value="1.0"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.005"/></inertial></link>
  <joint name="a" type="revolute"><parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.3" rpy="0.1 0.2 0.3"/><axis xyz="0.267261 -0.534522 0.801784"/>
    <limit lower="-3" upper="3" effort="10" velocity="3"/><dynamics damping="0.2" friction="0.4"/></joint>
  <joint name="fixed_mid" type="fixed"><parent link="l1"/><child link="massless"/>
    <origin xyz="0.2 0 0" rpy="0 0 0.5"/></joint>
  <joint name="b" type="prismatic"><parent link="massless"/><child link="l2"/>
    <origin xyz="0 0.1 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0.6 0.8"/>
    <limit lower="-1" upper="1" effort="10" velocity="3"/></joint>
  <joint name="c" type="continuous"><parent link="l2"/><child link="tool"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/><axis xyz="1 0 0"/></joint>
</robot>
