<?xml version="1.0"?>
<!-- A small round robot, 0.24 m across, 0.1 m high. -->
<robot name="puck">
  <link name="body">
    <visual><geometry><mesh filename="package://flextamp_real/meshes/maze/puck.stl"/></geometry><material name="body_colour"><color rgba="0.1 0.4 0.8 1"/></material></visual>
    <collision><geometry><mesh filename="package://flextamp_real/meshes/maze/puck.stl"/></geometry></collision>
  </link>
</robot>
