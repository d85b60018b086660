<?xml version="1.0"?>
<!-- PUMA 560: standard DH kinematics and the dynamic parameters of Armstrong, Khatib &
     Burdick (1986) as in Corke's Robotics Toolbox (mdl_puma560). See README.md for the
     DH -> URDF mapping and which numbers are assumed. Generated from the DH table. -->
<robot name="puma560">
  <!-- DH frame 0 at the world origin. -->
  <link name="base_link"/>

  <!-- joint 1: about z of DH frame 0. -->
  <joint name="joint1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.792526803190927" upper="2.792526803190927" effort="97.6" velocity="8.0"/>
  </joint>
  <!-- link 1: frame = DH frame 0 turned by q1. Its inertial frame is DH frame 1:
       xyz = (a, 0, d) + Rx(alpha) r, rpy = (alpha, 0, 0); r, m, I as published. -->
  <link name="link1">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.35" iyz="0" izz="0.0001"/>
    </inertial>
  </link>

  <!-- joint 2: about z of DH frame 1; origin = DH fixed part of link 1, Tz(d) Tx(a) Rx(alpha). -->
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link1"/>
    <origin xyz="0.0 0 0.0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.7853981633974483" upper="3.9269908169872414" effort="186.4" velocity="10.0"/>
  </joint>
  <!-- link 2: frame = DH frame 1 turned by q2. Its inertial frame is DH frame 2:
       xyz = (a, 0, d) + Rx(alpha) r, rpy = (alpha, 0, 0); r, m, I as published. -->
  <link name="link2">
    <inertial>
      <origin xyz="0.068 0.006 0.2275" rpy="0.0 0 0"/>
      <mass value="17.4"/>
      <inertia ixx="0.13" ixy="0" ixz="0" iyy="0.524" iyz="0" izz="0.539"/>
    </inertial>
  </link>

  <!-- joint 3: about z of DH frame 2; origin = DH fixed part of link 2, Tz(d) Tx(a) Rx(alpha). -->
  <joint name="joint3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.4318 0 0.0" rpy="0.0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.9269908169872414" upper="0.7853981633974483" effort="89.4" velocity="10.0"/>
  </joint>
  <!-- link 3: frame = DH frame 2 turned by q3. Its inertial frame is DH frame 3:
       xyz = (a, 0, d) + Rx(alpha) r, rpy = (alpha, 0, 0); r, m, I as published. -->
  <link name="link3">
    <inertial>
      <origin xyz="0.0 0.07 0.16415" rpy="-1.5707963267948966 0 0"/>
      <mass value="4.8"/>
      <inertia ixx="0.066" ixy="0" ixz="0" iyy="0.086" iyz="0" izz="0.0125"/>
    </inertial>
  </link>

  <!-- joint 4: about z of DH frame 3; origin = DH fixed part of link 3, Tz(d) Tx(a) Rx(alpha). -->
  <joint name="joint4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0.0203 0 0.15005" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.9198621771937625" upper="2.9670597283903604" effort="24.2" velocity="5.0"/>
  </joint>
  <!-- link 4: frame = DH frame 3 turned by q4. Its inertial frame is DH frame 4:
       xyz = (a, 0, d) + Rx(alpha) r, rpy = (alpha, 0, 0); r, m, I as published. -->
  <link name="link4">
    <inertial>
      <origin xyz="0.0 0.0 0.45080000000000003" rpy="1.5707963267948966 0 0"/>
      <mass value="0.82"/>
      <inertia ixx="0.0018" ixy="0" ixz="0" iyy="0.0013" iyz="0" izz="0.0018"/>
    </inertial>
  </link>

  <!-- joint 5: about z of DH frame 4; origin = DH fixed part of link 4, Tz(d) Tx(a) Rx(alpha). -->
  <joint name="joint5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0.0 0 0.4318" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.7453292519943295" upper="1.7453292519943295" effort="20.1" velocity="5.0"/>
  </joint>
  <!-- link 5: frame = DH frame 4 turned by q5. Its inertial frame is DH frame 5:
       xyz = (a, 0, d) + Rx(alpha) r, rpy = (alpha, 0, 0); r, m, I as published. -->
  <link name="link5">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 0 0"/>
      <mass value="0.34"/>
      <inertia ixx="0.0003" ixy="0" ixz="0" iyy="0.0004" iyz="0" izz="0.0003"/>
    </inertial>
  </link>

  <!-- joint 6: about z of DH frame 5; origin = DH fixed part of link 5, Tz(d) Tx(a) Rx(alpha). -->
  <joint name="joint6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0.0 0 0.0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.642575810304916" upper="4.642575810304916" effort="21.3" velocity="5.0"/>
  </joint>
  <!-- link 6: frame = DH frame 5 turned by q6. Its inertial frame is DH frame 6:
       xyz = (a, 0, d) + Rx(alpha) r, rpy = (alpha, 0, 0); r, m, I as published. -->
  <link name="link6">
    <inertial>
      <origin xyz="0.0 0.0 0.032" rpy="0.0 0 0"/>
      <mass value="0.09"/>
      <inertia ixx="0.00015" ixy="0" ixz="0" iyy="0.00015" iyz="0" izz="4e-05"/>
    </inertial>
  </link>

  <!-- The flange: DH frame 6 (a6 = d6 = alpha6 = 0). The payload sits at its origin. -->
  <joint name="flange_joint" type="fixed">
    <parent link="link6"/>
    <child link="flange"/>
    <origin xyz="0.0 0 0.0" rpy="0.0 0 0"/>
  </joint>
  <link name="flange"/>
</robot>
