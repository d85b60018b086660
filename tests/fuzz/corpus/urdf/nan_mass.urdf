<?xml version="1.0"?>
<!-- link1: mass is NaN -->
<robot name="nanmass">
  <link name="base"></link>
  <joint name="joint1" type="revolute"><parent link="base"/><child link="link1"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="10" velocity="2"/></joint>
  <link name="link1"><inertial><mass value="nan"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
</robot>
