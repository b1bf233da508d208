<?xml version="1.0"?>
<!-- slider.urdf's block on a slider whose joint frame is at (0.1, 0.2, 0.3) m, turned 90 degrees
     about z, with the axis written unnormalised (2 0 0 in the joint frame): it slides along the
     ground y axis. Its <visual> names a mesh that does not exist (ignored) and a <collision> box. -->
<robot name="slider-rotated">
  <link name="ground"/>
  <joint name="slide" type="prismatic">
    <parent link="ground"/>
    <child link="block"/>
    <origin xyz="0.1 0.2 0.3" rpy="0 0 1.5707963267948966"/>
    <axis xyz="2 0 0"/>
    <limit lower="-0.01" upper="0.01" effort="1" velocity="0.5"/>
  </joint>
  <link name="block">
    <visual><geometry><mesh filename="package://nowhere/block.stl"/></geometry></visual><collision><geometry><box size="1 1 1"/></geometry></collision><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
</robot>
