<?xml version="1.0"?>
<!-- Stacking (issue 21, item 2): both cans from counter A to counter B, the green one on the red
     one. The task plan takes the red can first; its Place rests it on counter B's top within the
     region's box of Facts, where the sampler finds room at run time; the green can's Place rests
     it on the red can's top where the red can stands then (<Support object="REDCAN"/>). No grasp,
     placement or pose is written: grasps from the cans' geometry for the gripper of link 14. The
     directory is found above this folder. -->
<Config>
  <Problemfiles>
    <pddldomain name="pddl/domain.pddl"/>
    <pddlproblem name="pddl/both_cans_a_to_b.pddl"/>
    <kautham name="tiago_kitchen_base.xml"/>
    <directory name="/demo/tiago_kitchen/"/>
  </Problemfiles>
  <States>
    <Initial>
      <Object name="REDCAN" kthname="redcan">0.8 -0.05 0.905 0 0 1 0</Object>
      <Object name="GREENCAN" kthname="greencan">0.75 -0.3 0.905 0 0 1 0</Object>
      <Robot name="TIAGO" controlfile="controls/base.cntr">0.54167 0.5 0</Robot>
    </Initial>
  </States>
  <Actions>
    <Pick robot="TIAGO" object="?can" region="COUNTERA">
      <Rob>0</Rob> <Link>14</Link>
      <Cont>controls/arm_counterA.cntr</Cont>
      <Regioncontrols>0 0.0208 0.0854 0.6807 0.9973 0.3884 0.2707 0.5 0.9</Regioncontrols>
    </Pick>
    <Move robot="TIAGO" region_from="COUNTERA" region_to="COUNTERB">
      <Rob>0</Rob> <Cont>controls/base.cntr</Cont>
      <Conf>0.54167 0.5 0</Conf> <Conf>0.5 0.64167 0.25</Conf>
    </Move>
    <Place robot="TIAGO" object="REDCAN" region="COUNTERB">
      <Obj>redcan</Obj> <Rob>0</Rob>
      <Cont>controls/arm_counterB.cntr</Cont>
      <Regioncontrols>0 0.0208 0.0854 0.6807 0.9973 0.3884 0.2707 0.5 0.9</Regioncontrols>
    </Place>
    <Place robot="TIAGO" object="GREENCAN" region="COUNTERB">
      <Obj>greencan</Obj> <Rob>0</Rob>
      <Cont>controls/arm_counterB.cntr</Cont>
      <Regioncontrols>0 0.0208 0.0854 0.6807 0.9973 0.3884 0.2707 0.5 0.9</Regioncontrols>
      <Support object="REDCAN"/>
    </Place>
  </Actions>
  <Facts in="in" handempty="handempty">
    <Region name="COUNTERA">0.7 1.3 -0.6 0.6</Region>
    <Region name="COUNTERB">-0.6 0.6 1.3 1.9</Region>
  </Facts>
</Config>
