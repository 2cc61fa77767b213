<?xml version="1.0"?>
<!-- A drink can, 66 mm across and 122 mm high, its frame at the middle of its bottom (Open Inventor). -->
<robot name="can">
  <link name="body">
    <visual><geometry><mesh filename="meshes/objects/can.iv"/></geometry><material name="body_colour"><color rgba="0.8 0.05 0.05 1"/></material></visual>
    <collision><geometry><mesh filename="meshes/objects/can.iv"/></geometry></collision>
  </link>
</robot>
