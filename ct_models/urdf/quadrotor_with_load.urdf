<?xml version="1.0"?>
<!--
  A quadrotor (0.5 kg, the same parameters as ct::models::Quadrotor) carrying a 0.1 kg load on a
  0.5 m massless cable that swings about the body's x and y axes (two passive revolute joints at
  the body origin). Plausible parameters chosen for ct_models.
-->
<robot name="quadrotor_with_load">
  <link name="body">
    <inertial><mass value="0.5"/>
      <inertia ixx="0.00232" ixy="0" ixz="0" iyy="0.00232" iyz="0" izz="0.004"/></inertial>
  </link>
  <joint name="cable_x" type="continuous">
    <parent link="body"/><child link="gimbal"/><axis xyz="1 0 0"/>
  </joint>
  <link name="gimbal"/>
  <joint name="cable_y" type="continuous">
    <parent link="gimbal"/><child link="cable"/><axis xyz="0 1 0"/>
  </joint>
  <link name="cable">
    <inertial><origin xyz="0 0 -0.5"/><mass value="0.1"/>
      <inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial>
  </link>
  <joint name="load_joint" type="fixed">
    <parent link="cable"/><child link="load"/><origin xyz="0 0 -0.5"/>
  </joint>
  <link name="load"/>
</robot>
