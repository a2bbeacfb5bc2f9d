<?xml version="1.0"?>
<!--
  An inverted pendulum for ct_models: one revolute joint about y and a uniform rod of 1 kg and
  1 m (centre of mass 0.5 m from the joint, I_com = m L^2 / 12 about x and y). The original
  Control Toolbox's pendulum parameters are not published; these are plausible round values.
  q = 0 hangs down, q = pi is upright.
-->
<robot name="inverted_pendulum">
  <link name="base"/>
  <joint name="pendulum_joint" type="continuous">
    <parent link="base"/><child link="pole"/>
    <axis xyz="0 1 0"/>
    <limit effort="20" velocity="20"/>
  </joint>
  <link name="pole">
    <inertial>
      <origin xyz="0 0 -0.5"/>
      <mass value="1.0"/>
      <inertia ixx="0.083333333333333" ixy="0" ixz="0" iyy="0.083333333333333" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="tip_joint" type="fixed">
    <parent link="pole"/><child link="tip"/><origin xyz="0 0 -1.0"/>
  </joint>
  <link name="tip"/>
</robot>
