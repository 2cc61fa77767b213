<?xml version="1.0"?>
<!-- A bar 0.3 x 0.08 x 0.08 m with chamfered edges (10 mm), its frame at its middle. -->
<robot name="bar">
  <link name="body">
    <visual><geometry><mesh filename="package://flextamp_real/meshes/flyer/bar.dae"/></geometry><material name="body_colour"><color rgba="0.8 0.6 0.1 1"/></material></visual>
    <collision><geometry><mesh filename="package://flextamp_real/meshes/flyer/bar.dae"/></geometry></collision>
  </link>
</robot>
