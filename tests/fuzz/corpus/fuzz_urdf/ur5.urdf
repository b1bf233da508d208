<?xml version="1.0"?>
<!--
  Universal Robots UR5 (CB-series), a fixed-base 6-joint arm, without meshes.

  Where the numbers come from
  - Kinematics: UR's published DH parameters of the UR5 ("DH parameters for calculations of
    kinematics and dynamics", universal-robots.com; also in ros-industrial/universal_robot
    ur_description/urdf/ur5.urdf.xacro):
      d1 = 0.089159, a2 = -0.425, a3 = -0.39225, d4 = 0.10915, d5 = 0.09465, d6 = 0.0823 (m),
      alpha = (pi/2, 0, 0, pi/2, -pi/2, 0).
    The joints are laid out as UniversalRobots/Universal_Robots_ROS2_Description does
    (urdf/ur_macro.xacro with its default kinematics): joint i's <origin> is
    Tx(a_{i-1}) Rx(alpha_{i-1}) Tz(d_i), every axis is z, so link i's frame is UR's DH frame i
    moved back by Tx(a_i) Rx(alpha_i); at q = 0, tool0 (= DH frame 6, UR's zero TCP at the flange)
    is at (a2 + a3, -(d4 + d6), d1 - d5) = (-0.81725, -0.19145, -0.005491) m in base_link.
    base_link is UR's "Base" frame (ur_description's `base`), without ROS's 180 degree turn.
  - Masses (kg): 3.7, 8.393, 2.33, 1.219, 1.219, 0.1879 (UR's published table;
    Universal_Robots_ROS2_Description config/ur5/physical_parameters.yaml). The base's 4.0 kg
    (ur_description) sits on the ground and does not enter the dynamics.
  - Centres of mass: UR's published values in its DH frames, e.g. upper arm (0.2125, 0, 0.11336)
    m, expressed in these link frames (as physical_parameters.yaml has them: upper arm
    (0.2125 + a2, 0, 0.11336), shoulder Rx(pi/2) (0, -0.02561, 0.00193), ...).
  - Inertias: the cylinder approximation of physical_parameters.yaml (UR publishes no tensors),
    about each centre of mass; the upper arm's and forearm's cylinders lie along the link's x
    axis (rpy 0 pi/2 0 turns the cylinder's z onto x).
  - Limits (issue 19): effort 150, 150, 150, 28, 28, 28 N m; speed pi rad/s; positions +-2 pi
    rad. Damping 0.
  tool0 is the only leaf, the default tip link. Units: m, kg, kg m^2, rad, N m, s.
-->
<robot name="ur5">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.0044333333333333334" ixy="0" ixz="0" iyy="0.0044333333333333334" iyz="0" izz="0.0072"/>
    </inertial>
  </link>

  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0.089159" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.141592653589793"/>
    <dynamics damping="0"/>
  </joint>

  <link name="shoulder_link">
    <inertial>
      <origin xyz="0 -0.00193 -0.02561" rpy="0 0 0"/>
      <mass value="3.7"/>
      <inertia ixx="0.014972358333333331" ixy="0" ixz="0" iyy="0.014972358333333331" iyz="0" izz="0.01040625"/>
    </inertial>
  </link>

  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.141592653589793"/>
    <dynamics damping="0"/>
  </joint>

  <link name="upper_arm_link">
    <inertial>
      <origin xyz="-0.2125 0 0.11336" rpy="0 1.5707963267948966 0"/>
      <mass value="8.393"/>
      <inertia ixx="0.13388583541666665" ixy="0" ixz="0" iyy="0.13388583541666665" iyz="0" izz="0.0151074"/>
    </inertial>
  </link>

  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="-0.425 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.141592653589793"/>
    <dynamics damping="0"/>
  </joint>

  <link name="forearm_link">
    <inertial>
      <origin xyz="-0.24225 0 0.0265" rpy="0 1.5707963267948966 0"/>
      <mass value="2.33"/>
      <inertia ixx="0.031216803515624995" ixy="0" ixz="0" iyy="0.031216803515624995" iyz="0" izz="0.004095"/>
    </inertial>
  </link>

  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_1_link"/>
    <origin xyz="-0.39225 0 0.10915" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.141592653589793"/>
    <dynamics damping="0"/>
  </joint>

  <link name="wrist_1_link">
    <inertial>
      <origin xyz="0 -0.01634 -0.0018" rpy="0 0 0"/>
      <mass value="1.219"/>
      <inertia ixx="0.002013889583333333" ixy="0" ixz="0" iyy="0.002013889583333333" iyz="0" izz="0.0021942"/>
    </inertial>
  </link>

  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/>
    <child link="wrist_2_link"/>
    <origin xyz="0 -0.09465 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.141592653589793"/>
    <dynamics damping="0"/>
  </joint>

  <link name="wrist_2_link">
    <inertial>
      <origin xyz="0 0.01634 -0.0018" rpy="0 0 0"/>
      <mass value="1.219"/>
      <inertia ixx="0.0018310395833333333" ixy="0" ixz="0" iyy="0.0018310395833333333" iyz="0" izz="0.0021942"/>
    </inertial>
  </link>

  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/>
    <child link="wrist_3_link"/>
    <origin xyz="0 0.0823 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.141592653589793"/>
    <dynamics damping="0"/>
  </joint>

  <link name="wrist_3_link">
    <inertial>
      <origin xyz="0 0 -0.001159" rpy="0 0 0"/>
      <mass value="0.1879"/>
      <inertia ixx="8.062475833333332e-05" ixy="0" ixz="0" iyy="8.062475833333332e-05" iyz="0" izz="0.0001321171875"/>
    </inertial>
  </link>

  <!-- The tool flange's frame (UR's zero TCP): DH frame 6, which is wrist_3_link's frame. -->
  <joint name="wrist_3_link-tool0_fixed_joint" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="tool0"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <link name="tool0"/>
</robot>
