<?xml version="1.0"?>
<!-- a floating joint on the chain -->
<robot name="floating">
  <link name="base"></link>
  <joint name="free" type="floating"><parent link="base"/><child link="link1"/><origin xyz="1 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="link1"><inertial><origin xyz="0.5 0 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
</robot>
