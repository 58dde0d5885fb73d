<?xml version="1.0"?>
<!-- A two-link test arm for spatula; its second link's collision is the wedge mesh beside
     this file. -->
<robot name="test-arm">
  <link name="base">
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <link name="arm">
    <inertial><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <collision><origin xyz="0 0 0"/></collision>
  </link>
  <link name="tool"/>
  <joint name="lift" type="prismatic">
    <parent link="base"/><child link="arm"/><origin xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/><limit lower="0" upper="0.5" effort="10" velocity="1"/>
  </joint>
  <joint name="tip" type="fixed"><parent link="arm"/><child link="tool"/><origin xyz="0.2 0 0"/></joint>
</robot>
