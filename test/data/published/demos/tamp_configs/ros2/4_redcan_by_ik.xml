<?xml version='1.0' encoding='UTF-8'?>
<!-- Written by test/data/published/make_copies.py from 4_redcan_by_ik.xml, ros2 style. -->
<Config>
  <Problemfiles>
    <!-- ros2 style: the folder is found inside the tree holding demos/ -->
    <pddldomain name="pddl/domain.pddl"/>
    <pddlproblem name="pddl/redcan_a_to_b.pddl"/>
    <kautham name="tiago_kitchen_base.xml"/>
    <directory name="/demos/tiago_kitchen/"/>
    <rviz name="tiago_kitchen.rviz"/>
  </Problemfiles>
  <States>
    <Initial>
      <!-- REDCAN -->
      <Object name="REDCAN" kthname="redcan">0.8 -0.05 0.905 0 0 1 0</Object>
      <!-- GREENCAN -->
      <Object name="GREENCAN" kthname="greencan">0.75 -0.3 0.905 0 0 1 0</Object>
      <Robot name="TIAGO" controlfile="controls/base.cntr">0.54167 0.5 0</Robot>
    </Initial>
  </States>
  <Actions>
    <!-- Pick TIAGO REDCAN COUNTERA -->
    <Pick region="COUNTERA" robot="TIAGO" object="REDCAN">
      <Obj>redcan</Obj> <Rob>0</Rob> <Link>14</Link>
      <Cont>controls/arm_counterA.cntr</Cont>
      <Regioncontrols>0 0.0208 0.0854 0.6807 0.9973 0.3884 0.2707 0.5 0.9</Regioncontrols>
      <Grasptransf grasp="lateral">-0.175 0 0.08 -0.70711 0 0 0.70711</Grasptransf>
      <Grasptransf grasp="top">0 0 0.255 -0.5 0.5 0.5 0.5</Grasptransf>
    </Pick>
    <!-- Move TIAGO COUNTERA COUNTERB -->
    <Move region_to="COUNTERB" robot="TIAGO" region_from="COUNTERA">
      <Rob>0</Rob> <Cont>controls/base.cntr</Cont>
      <Conf>0.54167 0.5 0</Conf> <Conf>0.5 0.64167 0.25</Conf>
    </Move>
    <!-- Place TIAGO REDCAN COUNTERB -->
    <Place region="COUNTERB" robot="TIAGO" object="REDCAN">
      <Obj>redcan</Obj> <Rob>0</Rob>
      <Cont>controls/arm_counterB.cntr</Cont>
      <Regioncontrols>0 0.0208 0.0854 0.6807 0.9973 0.3884 0.2707 0.5 0.9</Regioncontrols>
      <Poseregion>-0.25 0.1 1.4 1.5 0.905 0 0 1 1.5708</Poseregion>
    </Place>
  </Actions>
</Config>