<launch>
  <!-- Worker sets for tamp_bench.py, on one machine or several under one ROS master: set k is
       /w<k>/ff_node and /w<k>/kautham_node on host<k> (the node parameters of the demo's rostest).
         roslaunch flextamp tamp_workers.launch workers:=4 host2:=pc2 host3:=pc2
       then tamp_bench.py with the option worker-ns naming w0 w1 w2 w3 (docs/benchmarks.md).
       Another host needs this workspace built at the same path (the env-loader sources its
       setup.bash), ssh by key from here as `user`, and ROS_MASTER_URI / ROS_HOSTNAME naming hosts
       the others can reach (see docs/benchmarks.md). A host that is this one runs its nodes here, without ssh. -->
  <arg name="workers" default="2"/>
  <arg name="host0" default="localhost"/>
  <arg name="host1" default="localhost"/>
  <arg name="host2" default="localhost"/>
  <arg name="host3" default="localhost"/>
  <arg name="user" default="$(optenv USER)"/>  <!-- empty: ssh's own default -->
  <arg name="env_loader" default="$(find flextamp)/scripts/worker_env.sh"/>
  <machine name="m0" address="$(arg host0)" user="$(arg user)" env-loader="$(arg env_loader)" timeout="30"/>
  <machine name="m1" address="$(arg host1)" user="$(arg user)" env-loader="$(arg env_loader)" timeout="30"/>
  <machine name="m2" address="$(arg host2)" user="$(arg user)" env-loader="$(arg env_loader)" timeout="30"/>
  <machine name="m3" address="$(arg host3)" user="$(arg user)" env-loader="$(arg env_loader)" timeout="30"/>
  <group ns="w0">
    <node machine="m0" pkg="flextamp" type="ff_node" name="ff_node" output="log"/>
    <node machine="m0" pkg="flextamp" type="kautham_node" name="kautham_node" output="log">
      <param name="seed" value="1"/>
      <param name="ik_time" value="3"/>
    </node>
  </group>
  <group ns="w1" if="$(eval workers > 1)">
    <node machine="m1" pkg="flextamp" type="ff_node" name="ff_node" output="log"/>
    <node machine="m1" pkg="flextamp" type="kautham_node" name="kautham_node" output="log">
      <param name="seed" value="1"/>
      <param name="ik_time" value="3"/>
    </node>
  </group>
  <group ns="w2" if="$(eval workers > 2)">
    <node machine="m2" pkg="flextamp" type="ff_node" name="ff_node" output="log"/>
    <node machine="m2" pkg="flextamp" type="kautham_node" name="kautham_node" output="log">
      <param name="seed" value="1"/>
      <param name="ik_time" value="3"/>
    </node>
  </group>
  <group ns="w3" if="$(eval workers > 3)">
    <node machine="m3" pkg="flextamp" type="ff_node" name="ff_node" output="log"/>
    <node machine="m3" pkg="flextamp" type="kautham_node" name="kautham_node" output="log">
      <param name="seed" value="1"/>
      <param name="ik_time" value="3"/>
    </node>
  </group>
</launch>
