<robot name="merge">
  <link name="base"/>
  <joint name="hinge" type="continuous"><parent link="base"/><child link="a"/><axis xyz="0 0 2"/></joint>
  <link name="a"><inertial><origin xyz="0 0 0" rpy="0 0 1.57"/><mass value="2"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/></inertial></link>
  <joint name="weld" type="fixed"><parent link="a"/><child link="b"/><origin xyz="1 0 0" rpy="0 0 1.57"/></joint>
  <link name="b"><inertial><origin xyz="0.5 0 0" rpy="1.57 0 1.57"/><mass value="1"/>
    <inertia ixx="0.08" ixy="0" ixz="0" iyy="0.08" iyz="0" izz="0"/></inertial></link>
  <joint name="slide" type="prismatic"><parent link="b"/><child link="c"/><origin xyz="0 1 0"/><axis xyz="1 1 0"/>
    <limit lower="-1" upper="2" effort="3" velocity="4"/><dynamics damping="0.5" friction="0.1"/></joint>
  <link name="c"><inertial><mass value="0.5"/><inertia ixx="1" ixy="0.1" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="plate_weld" type="fixed"><parent link="base"/><child link="plate"/><origin xyz="0 0 -1"/></joint>
  <link name="plate"/>
</robot>
