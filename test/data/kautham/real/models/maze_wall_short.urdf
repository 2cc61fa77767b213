<?xml version="1.0"?>
<!-- A short maze wall 0.45 m long (along x). -->
<robot name="maze_wall_short">
  <link name="wall">
    <visual><geometry><mesh filename="meshes/maze/wall_short.stl"/></geometry><material name="wall_colour"><color rgba="0.7 0.7 0.6 1"/></material></visual>
    <collision><geometry><mesh filename="meshes/maze/wall_short.stl"/></geometry></collision>
  </link>
</robot>
