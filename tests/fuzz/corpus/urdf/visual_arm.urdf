<?xml version="1.0"?>
<!-- Visual fixtures: a scaled STL with a visual origin, a package:// OBJ on a link merged
     by a fixed joint, a missing mesh (warning + fallback), a box primitive on the world. -->
<robot name="visual_arm">
  <link name="base">
    <visual><origin xyz="0 0 -0.05"/><geometry><box size="0.2 0.2 0.1"/></geometry></visual>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="arm"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
  <link name="arm">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <visual>
      <origin xyz="0.5 0 0" rpy="0 0 1.5707963267948966"/>
      <geometry><mesh filename="meshes/tetra.stl" scale="2 3 4"/></geometry>
    </visual>
  </link>
  <joint name="bracket" type="fixed">
    <parent link="arm"/><child link="hand"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
  </joint>
  <link name="hand">
    <visual>
      <origin xyz="0 0 0.25"/>
      <geometry><mesh filename="package://fixture_pkg/meshes/cube.obj" scale="0.1 0.1 0.1"/></geometry>
    </visual>
  </link>
  <joint name="j2" type="continuous">
    <parent link="hand"/><child link="finger"/>
    <origin xyz="0.3 0 0"/><axis xyz="0 1 0"/>
  </joint>
  <link name="finger">
    <inertial><mass value="0.1"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <visual><geometry><mesh filename="meshes/no_such_mesh.stl"/></geometry></visual>
  </link>
  <joint name="finger_tip" type="fixed">
    <parent link="finger"/><child link="tip"/>
    <origin xyz="0.2 0 0"/>
  </joint>
  <link name="tip"/>
</robot>
