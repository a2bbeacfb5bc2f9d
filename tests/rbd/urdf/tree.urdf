<?xml version="1.0"?>
<!-- A branched test robot: a torso with two legs (one of them forked) and a head on a fixed
     neck. Parameters are made up for the tests. -->
<robot name="tree">
  <link name="torso">
    <inertial><origin xyz="0.02 -0.01 0.03" rpy="0.1 0 0.2"/><mass value="12.0"/>
      <inertia ixx="0.3" ixy="0.01" ixz="0" iyy="0.5" iyz="0.02" izz="0.6"/></inertial>
  </link>
  <joint name="neck" type="fixed">
    <parent link="torso"/><child link="head"/><origin xyz="0.3 0 0.2" rpy="0 0.2 0"/>
  </joint>
  <link name="head">
    <inertial><origin xyz="0 0 0.05"/><mass value="2.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.008"/></inertial>
  </link>
  <joint name="a_hip" type="revolute">
    <parent link="torso"/><child link="a_thigh"/>
    <origin xyz="0.3 0.2 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="100" velocity="5"/>
  </joint>
  <link name="a_thigh">
    <inertial><origin xyz="0 0 -0.15"/><mass value="2.5"/>
      <inertia ixx="0.02" ixy="0" ixz="0.001" iyy="0.021" iyz="0" izz="0.003"/></inertial>
  </link>
  <joint name="a_knee" type="revolute">
    <parent link="a_thigh"/><child link="a_shank"/>
    <origin xyz="0 0 -0.35" rpy="0 0.1 0"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="0.5" effort="100" velocity="5"/>
  </joint>
  <link name="a_shank">
    <inertial><origin xyz="0.01 0 -0.17"/><mass value="1.1"/>
      <inertia ixx="0.011" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="a_foot_joint" type="fixed">
    <parent link="a_shank"/><child link="a_foot"/><origin xyz="0 0 -0.35"/>
  </joint>
  <link name="a_foot"/>
  <joint name="b_hip" type="revolute">
    <parent link="torso"/><child link="b_thigh"/>
    <origin xyz="-0.3 -0.2 0" rpy="0.2 0 0"/><axis xyz="0 0.8 0.6"/>
    <limit lower="-1" upper="1" effort="100" velocity="5"/>
  </joint>
  <link name="b_thigh">
    <inertial><origin xyz="0 0.01 -0.14"/><mass value="2.7"/>
      <inertia ixx="0.025" ixy="0" ixz="0" iyy="0.024" iyz="0.001" izz="0.004"/></inertial>
  </link>
  <joint name="b_knee_1" type="revolute">
    <parent link="b_thigh"/><child link="b_shank_1"/>
    <origin xyz="0.05 0 -0.35"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="0.5" effort="100" velocity="5"/>
  </joint>
  <link name="b_shank_1">
    <inertial><origin xyz="0 0 -0.16"/><mass value="1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="b_knee_2" type="prismatic">
    <parent link="b_thigh"/><child link="b_shank_2"/>
    <origin xyz="-0.05 0 -0.3" rpy="0 0 0.4"/><axis xyz="0 0 1"/>
    <limit lower="-0.1" upper="0.1" effort="300" velocity="1"/>
  </joint>
  <link name="b_shank_2">
    <inertial><origin xyz="0 0 -0.1"/><mass value="0.8"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.0006"/></inertial>
  </link>
  <joint name="b_ankle" type="continuous">
    <parent link="b_shank_2"/><child link="b_foot"/>
    <origin xyz="0 0 -0.25"/><axis xyz="1 0 0"/>
  </joint>
  <link name="b_foot">
    <inertial><origin xyz="0.02 0 -0.02"/><mass value="0.4"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0006" iyz="0" izz="0.0004"/></inertial>
  </link>
</robot>
