<?xml version="1.0" encoding="UTF-8"?>
<!-- The rotation axis in Modifiers, bracketed ([v 0 1 0], as HOOPS writes
     it) or bare (v 1 0 0); angles bare (90) or bracketed ([90]). -->
<Animdef TicksPerSecond="10">
  <TargetObject Name="door" Path="SPATH:MODEL/house/door" Pivot="[0.45 0 0]"/>
  <TargetObject Name="hatch" Path="SPATH:MODEL/house/hatch" Pivot="[0 0 -0.3]"/>
  <Animation Name="door_open" Target="TOB:door">
    <Timeline>0 15 25</Timeline>
    <AxisRotInterpolator Name="hinge" Modifiers="[v 0 1 0]">[0] [80] [90]</AxisRotInterpolator>
  </Animation>
  <Animation Name="hatch_open" Target="TOB:hatch">
    <Timeline>0 20</Timeline>
    <AxisRotInterpolator Name="hinge" Modifiers="v 1 0 0">0 [-75.5]</AxisRotInterpolator>
  </Animation>
</Animdef>
