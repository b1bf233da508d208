<?xml version="1.0"?>
<!--
  Cart-pole (issue 19's cartpole-balance): a cart on a horizontal rail, a pole hinged on it.
  The classic Barto, Sutton and Anderson (1983) numbers: cart 1.0 kg, pole 0.1 kg, pole length
  1.0 m (half-length 0.5 m), the pole a uniform rod.

  State order (the order of the movable joints below): x = [cart position (m), pole angle (rad),
  cart speed (m/s), pole angular speed (rad/s)].
  - cart_slider: prismatic along the rail's x axis, the only actuated joint. Effort 20 N (the
    scenario's force bound). Position limits +-1 m are the rail's physical length: the scenario's
    +-0.5 m track bound is a state bound it sets itself, tighter than these. Velocity 5 m/s.
  - pole_hinge: continuous (a revolute joint without position bound: the pole may turn over)
    about the cart's y axis. Angle 0 is upright: the pole points along +z, its centre of mass
    0.5 m above the pivot, against gravity (0, 0, -9.81). A positive angle tips the top towards
    +x. Effort 0: unactuated (lpctl's default actuated set is every movable joint whose effort
    limit is not 0). Velocity 0: no speed bound (URDF requires the attribute; lpctl reads 0 as
    "no bound", see dynamics/robot/UrdfReader.h).
  Units: m, kg, kg m^2, rad, N, s.
-->
<robot name="cartpole">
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
      <mass value="0.1"/>
      <inertia ixx="0.0083333333333333333" ixy="0" ixz="0" iyy="0.0083333333333333333" iyz="0" izz="0"/>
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
