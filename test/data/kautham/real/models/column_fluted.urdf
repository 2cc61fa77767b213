<?xml version="1.0"?>
<!-- A fluted column 2.5 m high, exported in millimetres (scale 0.001). -->
<robot name="column_fluted">
  <link name="column">
    <visual><geometry><mesh filename="meshes/room/column_fluted_mm.stl" scale="0.001 0.001 0.001"/></geometry><material name="column_colour"><color rgba="0.9 0.88 0.8 1"/></material></visual>
    <collision><geometry><mesh filename="meshes/room/column_fluted_mm.stl" scale="0.001 0.001 0.001"/></geometry></collision>
  </link>
</robot>
