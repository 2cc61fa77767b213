<launch>
  <!-- The motion planning server: Kautham's services under /kautham_node/. -->
  <arg name="planner_time_limit" default="10"/>
  <arg name="seed" default="-1"/>
  <arg name="log_level" default="info"/>
  <node pkg="flextamp" type="kautham_node" name="kautham_node" output="screen">
    <param name="planner_time_limit" value="$(arg planner_time_limit)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="log_level" value="$(arg log_level)"/>
    <param name="ik_time" value="3"/>
  </node>
</launch>
