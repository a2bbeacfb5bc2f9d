<?xml version="1.0"?>
<!--
  HyQ, the hydraulic quadruped of the Istituto Italiano di Tecnologia, written for ct_models.
  Sources: the leg-link masses (hip assembly 2.93 kg, upper leg 2.638 kg, lower leg 0.881 kg),
  the trunk's centre of mass and the shape of its inertia follow the RobCoGen HyQ model that the
  original Control Toolbox shipped (iit::HyQ InertiaProperties); the 0.33 m lower leg (knee to
  foot) is from the same model. Semini et al., "Design of HyQ", Proc. IMechE Part I 225 (2011),
  describe the robot (about 1 m long, 0.35 m thigh, three hydraulic joints per leg).
  Plausible, not published here: the trunk mass is raised to 60 kg (the robot with on-board
  hydraulics, giving about 86 kg in total) with the RobCoGen trunk inertia scaled to it; the hip
  positions (+-0.3735, +-0.207, 0), the 0.08 m hip offset, the link centres of mass and
  rotational inertias (slender links), and the joint limits are chosen for this model.
  Joints: haa about x (abduction/adduction), hfe and kfe about y (hip and knee flexion/extension).
-->
<robot name="hyq">
  <link name="trunk">
    <inertial>
      <origin xyz="-0.0223 0.0 0.0387"/>
      <mass value="60.0"/>
      <inertia ixx="1.5317" ixy="0" ixz="0" iyy="7.0716" iyz="0" izz="7.671"/>
    </inertial>
  </link>
  <joint name="lf_haa_joint" type="revolute">
    <parent link="trunk"/><child link="lf_hipassembly"/>
    <origin xyz="0.3735 0.207 0"/><axis xyz="1 0 0"/>
    <limit lower="-1.22" upper="1.22" effort="150" velocity="12"/>
  </joint>
  <link name="lf_hipassembly">
    <inertial>
      <origin xyz="0.0 0.04 -0.02"/>
      <mass value="2.93"/>
      <inertia ixx="0.0052" ixy="0" ixz="0" iyy="0.0068" iyz="0" izz="0.0061"/>
    </inertial>
  </link>
  <joint name="lf_hfe_joint" type="revolute">
    <parent link="lf_hipassembly"/><child link="lf_upperleg"/>
    <origin xyz="0 0.08 0"/><axis xyz="0 1 0"/>
    <limit lower="-1.22" upper="1.22" effort="180" velocity="12"/>
  </joint>
  <link name="lf_upperleg">
    <inertial>
      <origin xyz="0.0 0.0 -0.15"/>
      <mass value="2.638"/>
      <inertia ixx="0.029" ixy="0" ixz="0" iyy="0.029" iyz="0" izz="0.0031"/>
    </inertial>
  </link>
  <joint name="lf_kfe_joint" type="revolute">
    <parent link="lf_upperleg"/><child link="lf_lowerleg"/>
    <origin xyz="0 0 -0.35"/><axis xyz="0 1 0"/>
    <limit lower="-2.4" upper="-0.2" effort="180" velocity="12"/>
  </joint>
  <link name="lf_lowerleg">
    <inertial>
      <origin xyz="0.0 0.0 -0.125"/>
      <mass value="0.881"/>
      <inertia ixx="0.0082" ixy="0" ixz="0" iyy="0.0082" iyz="0" izz="0.0004"/>
    </inertial>
  </link>
  <joint name="lf_foot_joint" type="fixed">
    <parent link="lf_lowerleg"/><child link="lf_foot"/>
    <origin xyz="0 0 -0.33"/>
  </joint>
  <link name="lf_foot"/>
  <joint name="rf_haa_joint" type="revolute">
    <parent link="trunk"/><child link="rf_hipassembly"/>
    <origin xyz="0.3735 -0.207 0"/><axis xyz="1 0 0"/>
    <limit lower="-1.22" upper="1.22" effort="150" velocity="12"/>
  </joint>
  <link name="rf_hipassembly">
    <inertial>
      <origin xyz="0.0 -0.04 -0.02"/>
      <mass value="2.93"/>
      <inertia ixx="0.0052" ixy="0" ixz="0" iyy="0.0068" iyz="0" izz="0.0061"/>
    </inertial>
  </link>
  <joint name="rf_hfe_joint" type="revolute">
    <parent link="rf_hipassembly"/><child link="rf_upperleg"/>
    <origin xyz="0 -0.08 0"/><axis xyz="0 1 0"/>
    <limit lower="-1.22" upper="1.22" effort="180" velocity="12"/>
  </joint>
  <link name="rf_upperleg">
    <inertial>
      <origin xyz="0.0 0.0 -0.15"/>
      <mass value="2.638"/>
      <inertia ixx="0.029" ixy="0" ixz="0" iyy="0.029" iyz="0" izz="0.0031"/>
    </inertial>
  </link>
  <joint name="rf_kfe_joint" type="revolute">
    <parent link="rf_upperleg"/><child link="rf_lowerleg"/>
    <origin xyz="0 0 -0.35"/><axis xyz="0 1 0"/>
    <limit lower="-2.4" upper="-0.2" effort="180" velocity="12"/>
  </joint>
  <link name="rf_lowerleg">
    <inertial>
      <origin xyz="0.0 0.0 -0.125"/>
      <mass value="0.881"/>
      <inertia ixx="0.0082" ixy="0" ixz="0" iyy="0.0082" iyz="0" izz="0.0004"/>
    </inertial>
  </link>
  <joint name="rf_foot_joint" type="fixed">
    <parent link="rf_lowerleg"/><child link="rf_foot"/>
    <origin xyz="0 0 -0.33"/>
  </joint>
  <link name="rf_foot"/>
  <joint name="lh_haa_joint" type="revolute">
    <parent link="trunk"/><child link="lh_hipassembly"/>
    <origin xyz="-0.3735 0.207 0"/><axis xyz="1 0 0"/>
    <limit lower="-1.22" upper="1.22" effort="150" velocity="12"/>
  </joint>
  <link name="lh_hipassembly">
    <inertial>
      <origin xyz="0.0 0.04 -0.02"/>
      <mass value="2.93"/>
      <inertia ixx="0.0052" ixy="0" ixz="0" iyy="0.0068" iyz="0" izz="0.0061"/>
    </inertial>
  </link>
  <joint name="lh_hfe_joint" type="revolute">
    <parent link="lh_hipassembly"/><child link="lh_upperleg"/>
    <origin xyz="0 0.08 0"/><axis xyz="0 1 0"/>
    <limit lower="-1.22" upper="1.22" effort="180" velocity="12"/>
  </joint>
  <link name="lh_upperleg">
    <inertial>
      <origin xyz="0.0 0.0 -0.15"/>
      <mass value="2.638"/>
      <inertia ixx="0.029" ixy="0" ixz="0" iyy="0.029" iyz="0" izz="0.0031"/>
    </inertial>
  </link>
  <joint name="lh_kfe_joint" type="revolute">
    <parent link="lh_upperleg"/><child link="lh_lowerleg"/>
    <origin xyz="0 0 -0.35"/><axis xyz="0 1 0"/>
    <limit lower="0.2" upper="2.4" effort="180" velocity="12"/>
  </joint>
  <link name="lh_lowerleg">
    <inertial>
      <origin xyz="0.0 0.0 -0.125"/>
      <mass value="0.881"/>
      <inertia ixx="0.0082" ixy="0" ixz="0" iyy="0.0082" iyz="0" izz="0.0004"/>
    </inertial>
  </link>
  <joint name="lh_foot_joint" type="fixed">
    <parent link="lh_lowerleg"/><child link="lh_foot"/>
    <origin xyz="0 0 -0.33"/>
  </joint>
  <link name="lh_foot"/>
  <joint name="rh_haa_joint" type="revolute">
    <parent link="trunk"/><child link="rh_hipassembly"/>
    <origin xyz="-0.3735 -0.207 0"/><axis xyz="1 0 0"/>
    <limit lower="-1.22" upper="1.22" effort="150" velocity="12"/>
  </joint>
  <link name="rh_hipassembly">
    <inertial>
      <origin xyz="0.0 -0.04 -0.02"/>
      <mass value="2.93"/>
      <inertia ixx="0.0052" ixy="0" ixz="0" iyy="0.0068" iyz="0" izz="0.0061"/>
    </inertial>
  </link>
  <joint name="rh_hfe_joint" type="revolute">
    <parent link="rh_hipassembly"/><child link="rh_upperleg"/>
    <origin xyz="0 -0.08 0"/><axis xyz="0 1 0"/>
    <limit lower="-1.22" upper="1.22" effort="180" velocity="12"/>
  </joint>
  <link name="rh_upperleg">
    <inertial>
      <origin xyz="0.0 0.0 -0.15"/>
      <mass value="2.638"/>
      <inertia ixx="0.029" ixy="0" ixz="0" iyy="0.029" iyz="0" izz="0.0031"/>
    </inertial>
  </link>
  <joint name="rh_kfe_joint" type="revolute">
    <parent link="rh_upperleg"/><child link="rh_lowerleg"/>
    <origin xyz="0 0 -0.35"/><axis xyz="0 1 0"/>
    <limit lower="0.2" upper="2.4" effort="180" velocity="12"/>
  </joint>
  <link name="rh_lowerleg">
    <inertial>
      <origin xyz="0.0 0.0 -0.125"/>
      <mass value="0.881"/>
      <inertia ixx="0.0082" ixy="0" ixz="0" iyy="0.0082" iyz="0" izz="0.0004"/>
    </inertial>
  </link>
  <joint name="rh_foot_joint" type="fixed">
    <parent link="rh_lowerleg"/><child link="rh_foot"/>
    <origin xyz="0 0 -0.33"/>
  </joint>
  <link name="rh_foot"/>
</robot>
