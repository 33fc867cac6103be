<?xml version="1.0" encoding="UTF-8"?>
<!-- The rotation axis [v 0 0 0] has no direction (the intended y axis is
     [v 0 1 0]). AXIS_ZERO. -->
<Animdef TicksPerSecond="10">
  <TargetObject Name="door" Path="SPATH:MODEL/house/door" Pivot="[0.45 0 0]"/>
  <Animation Name="door_open" Target="TOB:door">
    <Timeline>0 15</Timeline>
    <AxisRotInterpolator Name="hinge" Modifiers="[v 0 0 0]">0 90</AxisRotInterpolator>
  </Animation>
</Animdef>
