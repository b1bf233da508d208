<?xml version="1.0"?>
<!-- A pendulum about the ground y axis whose only mass is a fixed child: the link 'arm' is a
     massless frame, the 2 kg 'bob' is welded to it 0.5 m below the pivot turned 0.3 rad about x,
     with its centre of mass 0.1 m along its own x and its principal axes turned 0.7 rad about y
     (principal moments 0.01, 0.02, 0.025 kg m^2). The fixed child's mass properties merged into
     the moving body with both rotations decide the pendulum's moment of inertia about y
     (tests/app/TestRobotScenarios.cpp derives it independently). -->
<robot name="pendulum-fixed-bob">
  <link name="ground"/>
  <joint name="pivot" type="revolute">
    <parent link="ground"/>
    <child link="arm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="10" velocity="10"/>
  </joint>
  <link name="arm"/>
  <joint name="bob_weld" type="fixed">
    <parent link="arm"/>
    <child link="bob"/>
    <origin xyz="0 0 -0.5" rpy="0.3 0 0"/>
  </joint>
  <link name="bob">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0.7 0"/>
      <mass value="2"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.025"/>
    </inertial>
  </link>
</robot>
