<?xml version="1.0"?>
<!-- A wall 10 thick across the whole scene (300 x 300) with a square hole of 90 in its middle. -->
<robot name="wall">
  <link name="panels">
    <collision><origin xyz="0 0 -97.5"/><geometry><box size="10 300 105"/></geometry></collision>
    <collision><origin xyz="0 0 97.5"/><geometry><box size="10 300 105"/></geometry></collision>
    <collision><origin xyz="0 -97.5 0"/><geometry><box size="10 105 90"/></geometry></collision>
    <collision><origin xyz="0 97.5 0"/><geometry><box size="10 105 90"/></geometry></collision>
    <visual><origin xyz="0 0 -97.5"/><geometry><box size="10 300 105"/></geometry></visual>
    <visual><origin xyz="0 0 97.5"/><geometry><box size="10 300 105"/></geometry></visual>
    <visual><origin xyz="0 -97.5 0"/><geometry><box size="10 105 90"/></geometry></visual>
    <visual><origin xyz="0 97.5 0"/><geometry><box size="10 105 90"/></geometry></visual>
  </link>
</robot>
