<?xml version="1.0"?>
<package format="3">
  <name>flextamp</name>
  <version>0.1.0</version>
  <description>
    Task and motion planning for mobile manipulators, configured by a file: a Kautham-compatible
    motion planning server (OMPL, FCL), a Fast-Forward PDDL task planner, and a TAMP client.
  </description>
  <maintainer email="dev@flextamp.invalid">flextamp developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <build_depend>message_generation</build_depend>
  <build_depend>eigen</build_depend>
  <build_depend>liburdfdom-dev</build_depend>
  <build_depend>liburdfdom-headers-dev</build_depend>
  <build_depend>libompl-dev</build_depend>
  <build_depend>libfcl-dev</build_depend>
  <build_depend>assimp-dev</build_depend>
  <build_depend>libcoin-dev</build_depend>
  <build_depend>tinyxml2</build_depend>

  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>roslib</depend>
  <depend>sensor_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>actionlib</depend>
  <depend>actionlib_msgs</depend>

  <exec_depend>message_runtime</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>python3-lxml</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>rviz</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>gtest</test_depend>
  <test_depend>python3-pytest</test_depend>
</package>
