<?xml version="1.0"?>
<!-- A floor slab 8.6 x 5.6 x 0.05 m, its frame in the middle of its top face. -->
<robot name="floor_slab">
  <link name="slab">
    <visual><geometry><mesh filename="meshes/room/floor_slab.stl"/></geometry><material name="slab_colour"><color rgba="0.5 0.5 0.5 1"/></material></visual>
    <collision><geometry><mesh filename="meshes/room/floor_slab.stl"/></geometry></collision>
  </link>
</robot>
