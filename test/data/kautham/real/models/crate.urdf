<?xml version="1.0"?>
<!-- A closed crate, 0.2 x 0.26 x 0.3 m, its frame at the middle of its bottom (VRML 2). -->
<robot name="crate">
  <link name="body">
    <visual><geometry><mesh filename="meshes/objects/crate.wrl"/></geometry><material name="body_colour"><color rgba="0.55 0.4 0.25 1"/></material></visual>
    <collision><geometry><mesh filename="meshes/objects/crate.wrl"/></geometry></collision>
  </link>
</robot>
