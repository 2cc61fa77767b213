<launch>
  <!-- The TIAGo kitchen demo: task planner, motion planner, and the TAMP client on one instance.
       roslaunch flextamp tiago_kitchen.launch config:=$(rospack find flextamp)/demo/tiago_kitchen/configs/1_redcan_a_to_b.xml
       rviz:=true shows the scene in RViz as it is planned (the server publishes every change), and
       everything stays up after the client is done (Ctrl-C ends it); view_task.launch replays the task. -->
  <arg name="config" default="$(find flextamp)/demo/tiago_kitchen/configs/1_redcan_a_to_b.xml"/>
  <arg name="out" default="$(env PWD)/tiago_kitchen_task.xml"/>
  <arg name="rviz" default="false"/>
  <node pkg="flextamp" type="ff_node" name="ff_node" output="screen"/>
  <include file="$(find flextamp)/launch/kautham_server.launch"/>
  <node pkg="flextamp" type="tamp_client.py" name="tamp_client" output="screen" required="$(eval not rviz)"
        args="$(arg config) --out $(arg out)"/>
  <include if="$(arg rviz)" file="$(find flextamp)/launch/robot_view.launch"/>
</launch>
