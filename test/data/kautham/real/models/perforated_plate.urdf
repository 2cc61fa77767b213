<?xml version="1.0"?>
<!-- A plate 1.8 x 1.8 x 0.04 m standing in the yz plane: a hole of 0.2 m in its middle, eight of 0.1 m around it, all chamfered (4 mm). -->
<robot name="perforated_plate">
  <link name="plate">
    <visual><geometry><mesh filename="meshes/flyer/perforated_plate.stl"/></geometry><material name="plate_colour"><color rgba="0.6 0.6 0.65 1"/></material></visual>
    <collision><geometry><mesh filename="meshes/flyer/perforated_plate.stl"/></geometry></collision>
  </link>
</robot>
