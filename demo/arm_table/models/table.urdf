<?xml version="1.0"?>
<robot name="table">
  <link name="table">
    <visual><geometry><box size="0.9 1.0 0.05"/></geometry><material name="table"><color rgba="0.55 0.4 0.25 1"/></material></visual>
    <collision><geometry><box size="0.9 1.0 0.05"/></geometry></collision>
  </link>
</robot>
