<?xml version="1.0"?>
<robot name="branches">
  <link name="tip_b"/>
  <link name="torso"/>
  <link name="arm_a"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="arm_b"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="b_tip" type="fixed"><parent link="arm_b"/><child link="tip_b"/></joint>
  <joint name="z_shoulder" type="revolute"><parent link="torso"/><child link="arm_b"/><axis xyz="0 1 0"/>
    <limit effort="0" velocity="0"/><mimic joint="a_shoulder"/></joint>
  <joint name="a_shoulder" type="revolute"><parent link="torso"/><child link="arm_a"/>
    <limit lower="-3" upper="3" effort="10" velocity="2"/><safety_controller k_velocity="1"/></joint>
  <material name="grey"><color rgba="0.5 0.5 0.5 1"/></material>
  <link name="decor"><visual><geometry><mesh filename="package://missing.dae"/></geometry></visual></link>
  <joint name="decor_weld" type="floating"><parent link="torso"/><child link="decor"/></joint>
</robot>
