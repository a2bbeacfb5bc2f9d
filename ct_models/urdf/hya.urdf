<?xml version="1.0"?>
<!--
  HyA, a 6-DoF hydraulic arm with a fixed base, written for ct_models after the IIT HyA arm that
  the original Control Toolbox used. Its exact parameters are not published: the kinematic
  structure (shoulder yaw and pitch, elbow pitch, three wrist joints) and the plausible link
  lengths (0.3 m column, 0.45 m upper arm, 0.4 m forearm), masses (about 18 kg in total) and
  slender-link inertias are chosen for this model.
-->
<robot name="hya">
  <link name="base_link">
    <inertial><origin xyz="0 0 0.05"/><mass value="6.0"/>
      <inertia ixx="0.03" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.04"/></inertial>
  </link>
  <joint name="shoulder_aa" type="revolute">
    <parent link="base_link"/><child link="shoulder"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-2.8" upper="2.8" effort="200" velocity="3"/>
  </joint>
  <link name="shoulder">
    <inertial><origin xyz="0 0 0.12"/><mass value="4.0"/>
      <inertia ixx="0.035" ixy="0" ixz="0" iyy="0.035" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="shoulder_fe" type="revolute">
    <parent link="shoulder"/><child link="humerus"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="1.6" effort="200" velocity="3"/>
  </joint>
  <link name="humerus">
    <inertial><origin xyz="0.2 0 0"/><mass value="3.5"/>
      <inertia ixx="0.006" ixy="0" ixz="0" iyy="0.06" iyz="0" izz="0.06"/></inertial>
  </link>
  <joint name="elbow_fe" type="revolute">
    <parent link="humerus"/><child link="forearm"/>
    <origin xyz="0.45 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="120" velocity="4"/>
  </joint>
  <link name="forearm">
    <inertial><origin xyz="0.18 0 0"/><mass value="2.5"/>
      <inertia ixx="0.003" ixy="0" ixz="0" iyy="0.035" iyz="0" izz="0.035"/></inertial>
  </link>
  <joint name="wrist_r" type="revolute">
    <parent link="forearm"/><child link="wrist1"/>
    <origin xyz="0.4 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-3.0" upper="3.0" effort="40" velocity="6"/>
  </joint>
  <link name="wrist1">
    <inertial><origin xyz="0.03 0 0"/><mass value="1.0"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.0012" iyz="0" izz="0.0012"/></inertial>
  </link>
  <joint name="wrist_fe" type="revolute">
    <parent link="wrist1"/><child link="wrist2"/>
    <origin xyz="0.06 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="40" velocity="6"/>
  </joint>
  <link name="wrist2">
    <inertial><origin xyz="0.03 0 0"/><mass value="0.7"/>
      <inertia ixx="0.0006" ixy="0" ixz="0" iyy="0.0008" iyz="0" izz="0.0008"/></inertial>
  </link>
  <joint name="wrist_r2" type="revolute">
    <parent link="wrist2"/><child link="flange"/>
    <origin xyz="0.06 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-3.0" upper="3.0" effort="20" velocity="8"/>
  </joint>
  <link name="flange">
    <inertial><origin xyz="0.02 0 0"/><mass value="0.3"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0002"/></inertial>
  </link>
  <joint name="ee_joint" type="fixed">
    <parent link="flange"/><child link="ee"/><origin xyz="0.08 0 0"/>
  </joint>
  <link name="ee"/>
</robot>
