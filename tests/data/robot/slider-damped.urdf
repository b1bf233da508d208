<?xml version="1.0"?>
<!-- slider.urdf's 2 kg block with viscous joint damping 4 N s/m: in open loop without input
     v(t) = v0 exp(-2 t) and x(t) = x0 + v0 (1 - exp(-2 t)) / 2 (m, m/s, s). -->
<robot name="slider-damped">
  <link name="ground"/>
  <joint name="slide" type="prismatic">
    <parent link="ground"/>
    <child link="block"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.01" upper="0.01" effort="1" velocity="0.5"/>
    <dynamics damping="4"/>
  </joint>
  <link name="block">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
</robot>
