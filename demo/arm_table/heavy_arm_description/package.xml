<?xml version="1.0"?>
<package format="2"><name>heavy_arm_description</name><version>0.1.0</version><description>make_models.py</description><maintainer email="none@example.com">none</maintainer><license>BSD</license><buildtool_depend>catkin</buildtool_depend></package>
