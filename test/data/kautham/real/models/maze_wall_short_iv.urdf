<?xml version="1.0"?>
<!-- A short maze wall 0.45 m long (along x), chamfered (Open Inventor). -->
<robot name="maze_wall_short_iv">
  <link name="wall">
    <visual><geometry><mesh filename="meshes/maze/wall_short_chamfered.iv"/></geometry><material name="wall_colour"><color rgba="0.3 0.5 0.3 1"/></material></visual>
    <collision><geometry><mesh filename="meshes/maze/wall_short_chamfered.iv"/></geometry></collision>
  </link>
</robot>
