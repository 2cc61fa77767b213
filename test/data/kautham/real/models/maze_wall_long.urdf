<?xml version="1.0"?>
<!-- A maze wall 3.4 m long (along y), 0.1 m thick. -->
<robot name="maze_wall_long">
  <link name="wall">
    <visual><geometry><mesh filename="meshes/maze/wall_long.stl"/></geometry><material name="wall_colour"><color rgba="0.7 0.7 0.6 1"/></material></visual>
    <collision><geometry><mesh filename="meshes/maze/wall_long.stl"/></geometry></collision>
  </link>
</robot>
