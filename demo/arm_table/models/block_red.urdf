<?xml version="1.0"?>
<robot name="block_red">
  <link name="block_red">
    <visual><geometry><box size="0.05 0.05 0.05"/></geometry><material name="block_red"><color rgba="0.85 0.15 0.1 1"/></material></visual>
    <collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
</robot>
