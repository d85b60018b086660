<?xml version="1.0"?>
<!-- The two-link planar arm of Korayem & Nikoobin (2009), Table 1. See README.md.
     Moves in the vertical X-Z plane; gravity along -Z. q1 from world X towards +Z,
     q2 relative to link 1: both axes are -Y. -->
<robot name="twolink">
  <link name="base_link">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/base.obj"/></geometry>
    </visual>
  </link>

  <joint name="joint1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <!-- effort = stall torque 104 N·m, velocity = no-load speed 5.6 rad/s (Table 1);
         position limits +-2 pi: the paper imposes none. -->
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="104" velocity="5.6"/>
  </joint>

  <link name="link1">
    <inertial>
      <!-- mass centre at mid-link; Iyy = 0.166 kg m^2 about it (Table 1); Izz = Iyy as for a
           thin rod, Ixx small (assumed, does not enter the planar dynamics). -->
      <origin xyz="0.5 0 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.166" iyz="0" izz="0.166"/>
    </inertial>
    <visual>
      <origin xyz="0.5 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/link.stl"/></geometry>
    </visual>
  </link>

  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="104" velocity="5.6"/>
  </joint>

  <link name="link2">
    <inertial>
      <origin xyz="0.5 0 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.166" iyz="0" izz="0.166"/>
    </inertial>
    <visual>
      <origin xyz="0.5 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/link.stl"/></geometry>
    </visual>
  </link>

  <!-- The payload point: end of link 2. -->
  <joint name="tip_joint" type="fixed">
    <parent link="link2"/>
    <child link="tip"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
  </joint>

  <link name="tip">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </visual>
  </link>
</robot>
