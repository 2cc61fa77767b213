<?xml version="1.0"?>
<robot name="block_blue">
  <link name="block_blue">
    <visual><geometry><box size="0.05 0.05 0.05"/></geometry><material name="block_blue"><color rgba="0.15 0.3 0.85 1"/></material></visual>
    <collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
</robot>
