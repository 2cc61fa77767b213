<?xml version="1.0"?>
<!-- A narrow passage in non-metric units: the L-shaped body flies from one side of the wall to the
     other through its hole (90 x 90; the body's arms are 100 and 60 long, 20 thick). The wall is at
     x = 150; the body starts at x = 40 (control 40/300) and ends at x = 260, both turned a quarter
     about z (X1 = 0, X3 = 0.25: yaw 2 pi 0.25), so that its long arm (100) lies across the hole: it
     has to turn to pass. -->
<Problem name="lshape_through_hole">
  <Robot robot="lshape.urdf" scale="1">
    <Limits name="X" min="0" max="300"/>
    <Limits name="Y" min="0" max="300"/>
    <Limits name="Z" min="0" max="300"/>
    <Home X="0" Y="0" Z="0" WX="0" WY="0" WZ="1" TH="0"/>
  </Robot>
  <Obstacle obstacle="wall.urdf" scale="1">
    <Home X="150" Y="150" Z="150" WX="0" WY="0" WZ="1" TH="0"/>
  </Obstacle>
  <Controls robot="flyer.cntr"/>
  <Planner>
    <Parameters>
      <Name>omplRRTConnect</Name>
      <Parameter name="_Max Planning Time">5</Parameter>
      <Parameter name="Range">0.05</Parameter>
    </Parameters>
    <Queries>
      <Query>
        <Init>0.133333 0.5 0.5 0 0 0.25</Init>
        <Goal>0.866667 0.5 0.5 0 0 0.25</Goal>
      </Query>
    </Queries>
  </Planner>
</Problem>
