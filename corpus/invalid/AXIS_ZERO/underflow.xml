<?xml version="1.0" encoding="UTF-8"?>
<!-- The axis [v 1e-200 0 0] is too short to give a direction: its length
     underflows to zero. AXIS_ZERO. -->
<Animdef TicksPerSecond="10">
  <Animation Name="door_open" Target="SPATH:MODEL/house/door">
    <Timeline>0 15</Timeline>
    <AxisRotInterpolator Name="hinge" Modifiers="[v 1e-200 0 0]">0 90</AxisRotInterpolator>
  </Animation>
</Animdef>
