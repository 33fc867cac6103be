<?xml version="1.0" encoding="UTF-8"?>
<!-- The Target names a TargetObject but lacks the TOB: prefix, so it is no
     target at all. TARGET_PREFIX, suggesting TOB:hatch. -->
<Animdef TicksPerSecond="10">
  <TargetObject Name="hatch" Path="SPATH:MODEL/ship/hatch" Pivot="0 0 -0.4"/>
  <Animation Name="open" Target="hatch">
    <Timeline>0 20</Timeline>
    <AxisRotInterpolator Name="hinge" Modifiers="[v 1 0 0]">0 -95</AxisRotInterpolator>
  </Animation>
</Animdef>
