<?xml version="1.0"?>
<!-- only a fixed joint between root and tip -->
<robot name="empty">
  <link name="base"></link>
  <joint name="bolt" type="fixed"><parent link="base"/><child link="plate"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="plate"><inertial><origin xyz="0.5 0 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
</robot>
