<?xml version="1.0"?>
<!-- The arm on a table stacking its three blocks into a tower (issue 21): nothing written but the
     problem files, where the blocks stand and one element per action. Grasps come from the blocks'
     geometry for the hand's two fingers (their prismatic joints in the URDF), placements from the
     table's top within the TABLE region's box, or from the top of the block below where it stands
     when the step runs; the arm's base does not move, so each step starts where the arm is.
     Plan it with: tamp_client.py configs/stack_tower.xml -\-actions actions.py -\-out task.xml -->
<Config>
  <Problemfiles>
    <pddldomain name="pddl/domain.pddl"/>
    <pddlproblem name="pddl/tower.pddl"/>
    <kautham name="heavy_arm_blocks.xml"/>
    <directory name=".."/>
  </Problemfiles>
  <States>
    <Initial>
      <Object name="RED" kthname="block_red">0.45 -0.25 0.025 0 0 1 0</Object>
      <Object name="BLUE" kthname="block_blue">0.45 0.25 0.025 0 0 1 0</Object>
      <Object name="GREEN" kthname="block_green">0.6 0 0.025 0 0 1 0</Object>
      <Robot name="ARM" controlfile="arm.cntr">0.5 0.277343 0.5 0.238441 0.5 0.421353 0.635471 0.875</Robot>
    </Initial>
  </States>
  <Actions>
    <Pick robot="ARM"> <Rob>0</Rob> <Link>hand</Link> <Cont>arm.cntr</Cont> </Pick>
    <Unstack robot="ARM"> <Rob>0</Rob> <Link>hand</Link> <Cont>arm.cntr</Cont> </Unstack>
    <Place robot="ARM"> <Rob>0</Rob> <Cont>arm.cntr</Cont> </Place>
    <Stack robot="ARM" region="?below"> <Rob>0</Rob> <Cont>arm.cntr</Cont> <Support object="?below"/> </Stack>
  </Actions>
  <Facts in="in" on="on" clear="clear" handempty="handempty">
    <Region name="TABLE">0.25 0.7 -0.45 0.45</Region>
  </Facts>
</Config>
