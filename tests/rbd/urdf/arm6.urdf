<?xml version="1.0"?>
<!-- A test arm with every supported joint kind: coordinate and oblique axes, rotated joint and
     inertial origins, a prismatic joint, a continuous joint, and fixed links that carry mass.
     Parameters are made up for the tests. -->
<robot name="arm6">
  <link name="base_link">
    <inertial><origin xyz="0 0 0.05"/><mass value="5.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/></inertial>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base_link"/><child link="link1"/>
    <origin xyz="0 0 0.1" rpy="0 0 0.3"/><axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="150" velocity="3"/>
  </joint>
  <link name="link1">
    <inertial><origin xyz="0.01 0.02 0.15" rpy="0.1 0.2 0.3"/><mass value="3.2"/>
      <inertia ixx="0.031" ixy="0.001" ixz="-0.002" iyy="0.027" iyz="0.0015" izz="0.012"/></inertial>
  </link>
  <joint name="j2" type="revolute">
    <parent link="link1"/><child link="link2"/>
    <origin xyz="0.05 0 0.3" rpy="1.5707963267948966 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="150" velocity="3"/>
  </joint>
  <link name="link2">
    <inertial><origin xyz="0.2 0.01 -0.02" rpy="-0.2 0.1 0.05"/><mass value="2.4"/>
      <inertia ixx="0.006" ixy="0.0004" ixz="0.0002" iyy="0.041" iyz="-0.0003" izz="0.039"/></inertial>
  </link>
  <joint name="j3" type="revolute">
    <parent link="link2"/><child link="link3"/>
    <origin xyz="0.4 0 0" rpy="0 0.4 -0.2"/><axis xyz="0 0.6 0.8"/>
    <limit lower="-2.0" upper="2.0" effort="80" velocity="4"/>
  </joint>
  <link name="link3">
    <inertial><origin xyz="0.15 0 0.01"/><mass value="1.6"/>
      <inertia ixx="0.003" ixy="0" ixz="0.0001" iyy="0.017" iyz="0" izz="0.016"/></inertial>
  </link>
  <joint name="j4" type="prismatic">
    <parent link="link3"/><child link="link4"/>
    <origin xyz="0.3 0.02 0" rpy="0 0 0.1"/><axis xyz="1 0 0"/>
    <limit lower="-0.1" upper="0.2" effort="500" velocity="0.5"/>
  </joint>
  <link name="link4">
    <inertial><origin xyz="0.05 0 0"/><mass value="0.9"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/></inertial>
  </link>
  <joint name="j5" type="continuous">
    <parent link="link4"/><child link="link5"/>
    <origin xyz="0.1 0 0" rpy="0.3 0 0"/><axis xyz="1 0 0"/>
    <limit effort="30" velocity="6"/>
  </joint>
  <link name="link5">
    <inertial><origin xyz="0.03 0.005 0"/><mass value="0.6"/>
      <inertia ixx="0.0008" ixy="0" ixz="0" iyy="0.0009" iyz="0" izz="0.0007"/></inertial>
  </link>
  <joint name="tool_mount" type="fixed">
    <parent link="link5"/><child link="tool"/>
    <origin xyz="0.06 0 0.01" rpy="0 -0.5 0.2"/>
  </joint>
  <link name="tool">
    <inertial><origin xyz="0 0 0.02" rpy="0.3 0 0"/><mass value="0.3"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0001"/></inertial>
  </link>
  <joint name="j6" type="revolute">
    <parent link="tool"/><child link="link6"/>
    <origin xyz="0 0 0.05"/><axis xyz="0 0 -1"/>
    <limit lower="-3" upper="3" effort="10" velocity="8"/>
  </joint>
  <link name="link6">
    <inertial><origin xyz="0 0 0.03"/><mass value="0.2"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.00005"/></inertial>
  </link>
  <joint name="ee_fixed" type="fixed">
    <parent link="link6"/><child link="ee"/>
    <origin xyz="0.01 0.02 0.07" rpy="0.1 0.2 0.3"/>
  </joint>
  <link name="ee"/>
</robot>
