<?xml version="1.0"?>
<!-- joint1: axis is the zero vector -->
<robot name="zeroaxis">
  <link name="base"></link>
  <joint name="joint1" type="revolute"><parent link="base"/><child link="link1"/><origin xyz="1 0 0"/><axis xyz="0 0 0"/><limit lower="-3" upper="3" effort="10" velocity="2"/></joint>
  <link name="link1"><inertial><origin xyz="0.5 0 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
</robot>
