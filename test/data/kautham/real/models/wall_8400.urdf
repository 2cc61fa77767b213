<?xml version="1.0"?>
<!-- A wall 8.4 m long (along x), 0.12 m thick, 2.5 m high. -->
<robot name="wall_8400">
  <link name="wall">
    <visual><geometry><mesh filename="meshes/room/wall_8400.stl"/></geometry><material name="wall_colour"><color rgba="0.85 0.85 0.8 1"/></material></visual>
    <collision><geometry><mesh filename="meshes/room/wall_8400.stl"/></geometry></collision>
  </link>
</robot>
