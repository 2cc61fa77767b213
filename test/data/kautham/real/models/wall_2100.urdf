<?xml version="1.0"?>
<!-- A wall 2.1 m long (along x), 0.12 m thick, 2.5 m high. -->
<robot name="wall_2100">
  <link name="wall">
    <visual><geometry><mesh filename="meshes/room/wall_2100.stl"/></geometry><material name="wall_colour"><color rgba="0.85 0.85 0.8 1"/></material></visual>
    <collision><geometry><mesh filename="meshes/room/wall_2100.stl"/></geometry></collision>
  </link>
</robot>
