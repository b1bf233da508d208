<?xml version="1.0"?>
<!-- One 2 kg block on a prismatic joint along x (the open-loop timing tests: with gravity 0 and a
     piecewise-constant force the position is piecewise quadratic). Its position limits (+-0.01 m),
     speed limit (0.5 m/s) and effort (1 N) are LP bounds that open loop must not apply. -->
<robot name="slider">
  <link name="ground"/>
  <joint name="slide" type="prismatic">
    <parent link="ground"/>
    <child link="block"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.01" upper="0.01" effort="1" velocity="0.5"/>
  </joint>
  <link name="block">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
</robot>
