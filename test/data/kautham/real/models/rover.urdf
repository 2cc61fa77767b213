<?xml version="1.0"?>
<!-- A four-wheeled mobile base, 0.6 x 0.54 m, its frame on the ground under its middle: the wheels' lowest points are at z = 0. -->
<robot name="rover">
  <link name="chassis">
    <visual><geometry><mesh filename="package://flextamp_real/meshes/rover/rover.stl"/></geometry><material name="chassis_colour"><color rgba="0.2 0.3 0.6 1"/></material></visual>
    <collision><geometry><mesh filename="package://flextamp_real/meshes/rover/rover.stl"/></geometry></collision>
  </link>
</robot>
