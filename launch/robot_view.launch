<launch>
  <!-- What turns kautham_node's joint states into link frames, and RViz with our configuration.
       Both wait for /robot_description, which kautham_node sets when a problem opens (neither
       reads it again later). -->
  <arg name="rviz" default="true"/>
  <arg name="rviz_config" default="$(find flextamp)/rviz/flextamp.rviz"/>
  <arg name="wait_for_robot" value="bash -c 'until rosparam get /robot_description &gt;/dev/null 2&gt;&amp;1; do sleep 0.5; done; exec &quot;$0&quot; &quot;$@&quot;'"/>
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher" launch-prefix="$(arg wait_for_robot)"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(arg rviz_config)" launch-prefix="$(arg wait_for_robot)"/>
</launch>
