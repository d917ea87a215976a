<?xml version="1.0"?>
<robot name="every_element" xmlns:xacro="http://ros.org/wiki/xacro">
  <material name="blue"><color rgba="0 0 0.8 1"/></material>
  <link name="base">
    <inertial><origin xyz="0 0 0.1" rpy="0 0 0"/><mass value="2.5"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
    <visual name="v"><origin xyz="0 0 0.05" rpy="0 0 1.5707963"/><geometry><box size="0.2 0.3 0.1"/></geometry><material name="blue"/></visual>
    <collision><geometry><mesh filename="package://pkg/meshes/base.stl" scale="0.001 0.001 0.001"/></geometry></collision>
  </link>
  <link name="upper">
    <visual><geometry><cylinder radius="0.04" length="0.3"/></geometry><material name="red"><color rgba="1 0 0 1"/><texture filename="t.png"/></material></visual>
    <collision><origin xyz="0 0 0.15"/><geometry><cylinder radius="0.05" length="0.3"/></geometry></collision>
    <collision><geometry><sphere radius="0.06"/></geometry></collision>
  </link>
  <link name="fore"><collision><geometry><mesh filename="file:///tmp/fore.dae"/></geometry></collision></link>
  <link name="slider"><visual><geometry><mesh filename="meshes/slider.obj"/></geometry></visual></link>
  <link name="free"/>
  <link name="flat"/>
  <link name="finger"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="upper"/>
    <origin xyz="0 0 0.1" rpy="0.1 -0.2 0.3"/><axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" velocity="2.1" effort="87"/>
    <dynamics damping="0.1" friction="0.2"/>
    <safety_controller soft_lower_limit="-2.8" soft_upper_limit="2.8" k_position="100" k_velocity="40"/>
    <calibration rising="0.0"/>
  </joint>
  <joint name="elbow" type="continuous"><parent link="upper"/><child link="fore"/><origin xyz="0 0 0.3"/><axis xyz="0 1 0"/></joint>
  <joint name="rail" type="prismatic"><parent link="fore"/><child link="slider"/><axis xyz="1 0 0"/><limit lower="0" upper="0.2" velocity="0.1" effort="10"/></joint>
  <joint name="float" type="floating"><parent link="base"/><child link="free"/></joint>
  <joint name="plane" type="planar"><parent link="base"/><child link="flat"/><axis xyz="0 0 1"/></joint>
  <joint name="grip" type="prismatic"><parent link="slider"/><child link="finger"/><axis xyz="0 1 0"/><limit lower="0" upper="0.04" velocity="0.2" effort="20"/><mimic joint="rail" multiplier="0.5" offset="0"/></joint>
  <transmission name="t"><type>transmission_interface/SimpleTransmission</type><joint name="shoulder"/></transmission>
  <gazebo reference="base"><material>Gazebo/Blue</material></gazebo>
</robot>
