<launch>
  <!-- A task file replayed in its Kautham problem, for RViz: the motion server publishes the scene
       markers (~scene), joint states and the base tf; robot_state_publisher does the links.
       roslaunch flextamp view_task.launch problem:=$(rospack find flextamp)/demo/tiago_kitchen/tiago_kitchen_base.xml task:=$PWD/log/demo/task.xml
       task:="" plays nothing: the scene is whatever the server's clients make it. -->
  <arg name="problem" default=""/>
  <arg name="task" default=""/>
  <arg name="rate" default="50"/>
  <arg name="loop" default="true"/>
  <arg name="rviz" default="true"/>
  <arg name="rviz_config" default="$(find flextamp)/rviz/flextamp.rviz"/>
  <include file="$(find flextamp)/launch/kautham_server.launch"/>
  <include file="$(find flextamp)/launch/robot_view.launch">
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="rviz_config" value="$(arg rviz_config)"/>
  </include>
  <node if="$(eval task != '')" pkg="flextamp" type="play_task.py" name="play_task" output="screen"
        args="$(eval '%s %s --rate %s' % (problem, task, rate) + (' --loop' if loop else ''))"/>
</launch>
