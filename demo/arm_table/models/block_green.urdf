<?xml version="1.0"?>
<robot name="block_green">
  <link name="block_green">
    <visual><geometry><box size="0.05 0.05 0.05"/></geometry><material name="block_green"><color rgba="0.1 0.6 0.2 1"/></material></visual>
    <collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
</robot>
