<?xml version="1.0"?>
<!-- A table, 0.7 x 0.9 m, its top at 0.74 m (COLLADA, Z_UP, metres). -->
<robot name="table">
  <link name="top_and_legs">
    <visual><geometry><mesh filename="package://flextamp_real/meshes/objects/table.dae"/></geometry><material name="top_and_legs_colour"><color rgba="0.6 0.45 0.3 1"/></material></visual>
    <collision><geometry><mesh filename="package://flextamp_real/meshes/objects/table.dae"/></geometry></collision>
  </link>
</robot>
