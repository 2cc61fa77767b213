<?xml version='1.0' encoding='UTF-8'?>
<!-- Written by test/data/published/make_copies.py from 2_redcan_other_pose.xml, ros1 style. -->
<Config>
  <Problemfiles>
    <!-- ros1 style: the folder is found inside the tree holding demos/ -->
    <pddldomain name="pddl/domain.pddl"/>
    <pddlproblem name="pddl/redcan_a_to_b.pddl"/>
    <kautham name="tiago_kitchen_base.xml"/>
    <directory name="/demos/tiago_kitchen/"/>
    <graspit name=""/>
    <rviz name="tiago_kitchen.rviz"/>
  </Problemfiles>
  <States>
    <Initial>
      <!-- REDCAN -->
      <Object name="REDCAN" kthindex="2">0.75 -0.15 0.905 0 0 1 0</Object>
      <!-- GREENCAN -->
      <Object name="GREENCAN" kthindex="3">0.75 -0.3 0.905 0 0 1 0</Object>
      <Robot name="TIAGO" controlfile="controls/base.cntr">0.54167 0.5 0</Robot>
    </Initial>
  </States>
  <Actions>
    <!-- Pick TIAGO REDCAN COUNTERA -->
    <Pick object="REDCAN" region="COUNTERA" robot="TIAGO">
      <Obj>2</Obj> <Rob>0</Rob> <Link>14</Link>
      <Cont>controls/arm_counterA.cntr</Cont>
      <Regioncontrols>0 0.0208 0.0854 0.6807 0.9973 0.3884 0.2707 0.5 0.9</Regioncontrols>
      <Graspcontrols grasp="top">1 0.70177 1 0.95196 0.84436 0.26068 0.91168 0.22408 0.9</Graspcontrols>
    </Pick>
    <!-- Move TIAGO COUNTERA COUNTERB -->
    <Move region_from="COUNTERA" region_to="COUNTERB" robot="TIAGO">
      <Rob>0</Rob> <Cont>controls/base.cntr</Cont>
      <InitControls>0.54167 0.5 0</InitControls> <GoalControls>0.5 0.64167 0.25</GoalControls>
    </Move>
    <!-- Place TIAGO REDCAN COUNTERB -->
    <Place object="REDCAN" region="COUNTERB" robot="TIAGO">
      <Obj>2</Obj> <Rob>0</Rob>
      <Cont>controls/arm_counterB.cntr</Cont>
      <Regioncontrols>0 0.0208 0.0854 0.6807 0.9973 0.3884 0.2707 0.5 0.9</Regioncontrols>
      <Graspcontrols grasp="lateral">0.011172 0.27394 1 0.27607 0.85897 0.38476 0 0.13235 0.9</Graspcontrols>
      <Graspcontrols grasp="top">0.88178 0.42614 1 0.47529 0.74529 0 0.96246 0.69324 0.9</Graspcontrols>
    </Place>
  </Actions>
</Config>