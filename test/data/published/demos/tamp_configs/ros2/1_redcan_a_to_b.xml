<?xml version='1.0' encoding='UTF-8'?>
<!-- Written by test/data/published/make_copies.py from 1_redcan_a_to_b.xml, ros2 style. -->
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
      <Graspconf grasp="lateral">0.1232 0.11221 0.77921 0.20976 1 0.35295 0 0.068543 0.9</Graspconf>
      <Graspconf grasp="top">1 0.77222 1 0.93336 0.82163 0.25527 0.91247 0.29657 0.9</Graspconf>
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
      <Graspconf grasp="lateral">0.011172 0.27394 1 0.27607 0.85897 0.38476 0 0.13235 0.9</Graspconf>
      <Graspconf grasp="top">0.88178 0.42614 1 0.47529 0.74529 0 0.96246 0.69324 0.9</Graspconf>
    </Place>
  </Actions>
</Config>