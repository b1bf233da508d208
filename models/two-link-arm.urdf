<?xml version="1.0"?>
<!--
  The report's planar two-link arm (dynamics/TwoLinkArm.h; built in as
  dynamics::twoLinkArmDescription(1, 1, 1, 1)): two uniform slender rods of 1 kg and 1 m, each
  along its link's +x axis, on two continuous joints about z (no position bound, no effort
  limit: give the controller's input bound with umax), and a massless "tip" frame at the end of
  link 2. No gravity is implied: the report's runs use gravity 0,0,0.

  Rod inertia about its centre: 0 about its own axis (x), m l^2 / 12 = 1/12 kg m^2 about y and z.
  Units: m, kg, kg m^2, rad.
-->
<robot name="two-link-arm">
  <link name="base"/>

  <joint name="shoulder" type="continuous">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>

  <link name="link1">
    <inertial>
      <origin xyz="0.5 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0.083333333333333333" iyz="0" izz="0.083333333333333333"/>
    </inertial>
  </link>

  <joint name="elbow" type="continuous">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>

  <link name="link2">
    <inertial>
      <origin xyz="0.5 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0.083333333333333333" iyz="0" izz="0.083333333333333333"/>
    </inertial>
  </link>

  <!-- The end effector: the default tip link (the chain's only leaf). -->
  <joint name="tip_joint" type="fixed">
    <parent link="link2"/>
    <child link="tip"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
  </joint>

  <link name="tip"/>
</robot>
