<?xml version="1.0"?>
<!-- A six-joint arm on a pedestal (base frame 0.76 m above its foot) with a parallel gripper: two
     fingers on prismatic joints, the right one turned half a turn so that both open for positive
     values, and following the left one by its <mimic>. Meshes as exported: STL and COLLADA, by
     package:// names. -->
<robot name="arm">
  <link name="base_link">
    <visual><geometry><mesh filename="package://flextamp_real/meshes/arm/base_link.stl"/></geometry><material name="base_link_colour"><color rgba="0.25 0.25 0.28 1"/></material></visual>
    <collision><geometry><mesh filename="package://flextamp_real/meshes/arm/base_link.stl"/></geometry></collision>
  </link>
  <link name="shoulder_link">
    <visual><geometry><mesh filename="package://flextamp_real/meshes/arm/shoulder_link.dae"/></geometry><material name="shoulder_link_colour"><color rgba="0.85 0.55 0.1 1"/></material></visual>
    <collision><geometry><mesh filename="package://flextamp_real/meshes/arm/shoulder_link.dae"/></geometry></collision>
  </link>
  <link name="upper_arm_link">
    <visual><geometry><mesh filename="package://flextamp_real/meshes/arm/upper_arm_link.stl"/></geometry><material name="upper_arm_link_colour"><color rgba="0.85 0.55 0.1 1"/></material></visual>
    <collision><geometry><mesh filename="package://flextamp_real/meshes/arm/upper_arm_link.stl"/></geometry></collision>
  </link>
  <link name="forearm_link">
    <visual><geometry><mesh filename="package://flextamp_real/meshes/arm/forearm_link.dae"/></geometry><material name="forearm_link_colour"><color rgba="0.85 0.55 0.1 1"/></material></visual>
    <collision><geometry><mesh filename="package://flextamp_real/meshes/arm/forearm_link.dae"/></geometry></collision>
  </link>
  <link name="wrist_1_link">
    <visual><geometry><mesh filename="package://flextamp_real/meshes/arm/wrist_1_link.stl"/></geometry><material name="wrist_1_link_colour"><color rgba="0.3 0.3 0.32 1"/></material></visual>
    <collision><geometry><mesh filename="package://flextamp_real/meshes/arm/wrist_1_link.stl"/></geometry></collision>
  </link>
  <link name="wrist_2_link">
    <visual><geometry><mesh filename="package://flextamp_real/meshes/arm/wrist_2_link.stl"/></geometry><material name="wrist_2_link_colour"><color rgba="0.3 0.3 0.32 1"/></material></visual>
    <collision><geometry><mesh filename="package://flextamp_real/meshes/arm/wrist_2_link.stl"/></geometry></collision>
  </link>
  <link name="wrist_3_link">
    <visual><geometry><mesh filename="package://flextamp_real/meshes/arm/wrist_3_link.stl"/></geometry><material name="wrist_3_link_colour"><color rgba="0.6 0.6 0.62 1"/></material></visual>
    <collision><geometry><mesh filename="package://flextamp_real/meshes/arm/wrist_3_link.stl"/></geometry></collision>
  </link>
  <link name="gripper_palm">
    <visual><geometry><mesh filename="package://flextamp_real/meshes/arm/gripper_palm.dae"/></geometry><material name="gripper_palm_colour"><color rgba="0.15 0.15 0.15 1"/></material></visual>
    <collision><geometry><mesh filename="package://flextamp_real/meshes/arm/gripper_palm.dae"/></geometry></collision>
  </link>
  <link name="left_finger">
    <visual><geometry><mesh filename="package://flextamp_real/meshes/arm/gripper_finger.stl"/></geometry><material name="left_finger_colour"><color rgba="0.9 0.9 0.9 1"/></material></visual>
    <collision><geometry><mesh filename="package://flextamp_real/meshes/arm/gripper_finger.stl"/></geometry></collision>
  </link>
  <link name="right_finger">
    <visual><geometry><mesh filename="package://flextamp_real/meshes/arm/gripper_finger.stl"/></geometry><material name="right_finger_colour"><color rgba="0.9 0.9 0.9 1"/></material></visual>
    <collision><geometry><mesh filename="package://flextamp_real/meshes/arm/gripper_finger.stl"/></geometry></collision>
  </link>
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="150" velocity="3.15"/>
  </joint>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0 0.16" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="150" velocity="3.15"/>
  </joint>
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="0 0 0.40000000000000002" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="150" velocity="3.15"/>
  </joint>
  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_1_link"/>
    <origin xyz="0 0 0.34999999999999998" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="150" velocity="3.15"/>
  </joint>
  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/>
    <child link="wrist_2_link"/>
    <origin xyz="0 0 0.10000000000000001" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.0" upper="2.0" effort="150" velocity="3.15"/>
  </joint>
  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/>
    <child link="wrist_3_link"/>
    <origin xyz="0 0 0.059999999999999998" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="150" velocity="3.15"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="gripper_palm"/>
    <origin xyz="0 0 0.014999999999999999" rpy="0 0 0"/>
  </joint>
  <joint name="left_finger_joint" type="prismatic">
    <parent link="gripper_palm"/>
    <child link="left_finger"/>
    <origin xyz="0 0.01 0.041000000000000002" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.045" effort="40" velocity="0.1"/>
  </joint>
  <joint name="right_finger_joint" type="prismatic">
    <parent link="gripper_palm"/>
    <child link="right_finger"/>
    <origin xyz="0 -0.01 0.041000000000000002" rpy="0 0 3.1415926535897931"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.045" effort="40" velocity="0.1"/>
    <mimic joint="left_finger_joint" multiplier="1" offset="0"/>
  </joint>
</robot>
