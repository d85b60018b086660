<?xml version="1.0"?>
<!-- A small three-link articulated arm: waist (about world Z), shoulder and elbow (about
     horizontal axes). All numbers are ASSUMED (plausible for a small arm), see README.md. -->
<robot name="threelink">
  <link name="base_link"/>

  <!-- Waist: about world +Z at the origin. -->
  <joint name="waist" type="revolute">
    <parent link="base_link"/>
    <child link="column"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="60" velocity="3"/>
  </joint>

  <!-- Column: solid cylinder 5 kg, radius 0.05 m, height 0.3 m, centred at z = 0.15 m.
       Izz = m r^2 / 2, Ixx = Iyy = m (3 r^2 + h^2) / 12. -->
  <link name="column">
    <inertial>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <mass value="5"/>
      <inertia ixx="0.040625" ixy="0" ixz="0" iyy="0.040625" iyz="0" izz="0.00625"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.3"/></geometry>
    </visual>
  </link>

  <!-- Shoulder: 0.3 m up the column, horizontal axis. Axis -Y, as in the two-link arm, so
       q2 > 0 lifts the upper arm from the column's X axis towards +Z. -->
  <joint name="shoulder" type="revolute">
    <parent link="column"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="60" velocity="3"/>
  </joint>

  <!-- Upper arm: 3 kg, box 0.5 x 0.05 x 0.05 m along X, centred at x = 0.25 m.
       Ixx = m (b^2 + c^2) / 12, Iyy = Izz = m (L^2 + b^2) / 12. -->
  <link name="upper_arm">
    <inertial>
      <origin xyz="0.25 0 0" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.00125" ixy="0" ixz="0" iyy="0.063125" iyz="0" izz="0.063125"/>
    </inertial>
    <visual>
      <origin xyz="0.25 0 0" rpy="0 0 0"/>
      <geometry><box size="0.5 0.05 0.05"/></geometry>
    </visual>
  </link>

  <!-- Elbow: at the end of the upper arm, horizontal axis -Y. -->
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.6179938779914944" upper="2.6179938779914944" effort="30" velocity="4"/>
  </joint>

  <!-- Forearm: 2 kg, box 0.5 x 0.04 x 0.04 m along X, centred at x = 0.25 m. -->
  <link name="forearm">
    <inertial>
      <origin xyz="0.25 0 0" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.00053333333333333333" ixy="0" ixz="0" iyy="0.041933333333333333" iyz="0" izz="0.041933333333333333"/>
    </inertial>
    <visual>
      <origin xyz="0.25 0 0" rpy="0 0 0"/>
      <geometry><box size="0.5 0.04 0.04"/></geometry>
    </visual>
  </link>

  <!-- The payload point: end of the forearm. -->
  <joint name="tip_joint" type="fixed">
    <parent link="forearm"/>
    <child link="tip"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tip"/>
</robot>
