<?xml version="1.0"?>
<!-- models/cartpole.urdf with a pole three times as heavy (0.3 kg, the same 1 m uniform rod:
     m L^2 / 12 = 0.025 kg m^2): "another cart-pole" for cartpole-balance --urdf (issue 19). -->
<robot name="cartpole-heavy-pole">
  <!-- The rail: the root link, on the ground. -->
  <link name="rail"/>

  <joint name="cart_slider" type="prismatic">
    <parent link="rail"/>
    <child link="cart"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="20" velocity="5"/>
    <dynamics damping="0"/>
  </joint>

  <!-- A 0.2 x 0.1 x 0.1 m box of 1 kg (its inertia does not matter on a slider). -->
  <link name="cart">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.0016666666666666668" ixy="0" ixz="0" iyy="0.0041666666666666666" iyz="0"
               izz="0.0041666666666666666"/>
    </inertial>
  </link>

  <joint name="pole_hinge" type="continuous">
    <parent link="cart"/>
    <child link="pole"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="0" velocity="0"/>
    <dynamics damping="0"/>
  </joint>

  <!-- Uniform rod of 0.1 kg, 1 m along +z: m L^2 / 12 about x and y at its centre, 0 about z. -->
  <link name="pole">
    <inertial>
      <origin xyz="0 0 0.5" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.025" ixy="0" ixz="0" iyy="0.025" iyz="0" izz="0"/>
    </inertial>
  </link>

  <!-- The pole's free end: the default tip link. -->
  <joint name="pole_tip_joint" type="fixed">
    <parent link="pole"/>
    <child link="pole_tip"/>
    <origin xyz="0 0 1" rpy="0 0 0"/>
  </joint>

  <link name="pole_tip"/>
</robot>
