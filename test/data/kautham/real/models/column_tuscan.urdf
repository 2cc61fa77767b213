<?xml version="1.0"?>
<!-- A plain column 2.5 m high (COLLADA). -->
<robot name="column_tuscan">
  <link name="column">
    <visual><geometry><mesh filename="meshes/room/column_tuscan.dae"/></geometry><material name="column_colour"><color rgba="0.9 0.88 0.8 1"/></material></visual>
    <collision><geometry><mesh filename="meshes/room/column_tuscan.dae"/></geometry></collision>
  </link>
</robot>
