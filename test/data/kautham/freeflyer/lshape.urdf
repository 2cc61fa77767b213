<?xml version="1.0"?>
<!-- An L-shaped free-flying body in scene units (hundreds across): arms of 100 and 60, 20 thick. -->
<robot name="lshape">
  <link name="body">
    <collision><origin xyz="40 0 0"/><geometry><box size="100 20 20"/></geometry></collision>
    <collision><origin xyz="0 30 0"/><geometry><box size="20 60 20"/></geometry></collision>
    <visual><origin xyz="40 0 0"/><geometry><box size="100 20 20"/></geometry></visual>
    <visual><origin xyz="0 30 0"/><geometry><box size="20 60 20"/></geometry></visual>
  </link>
</robot>
