<?xml version="1.0" encoding="UTF-8"?>
<!-- A fly-through exported in micrometres: positions and the pivot of
     3e10 and more are beyond the format's range of key values (-1e10..1e10),
     where a spline through them could overflow a float. NUMBER_INVALID. -->
<Animdef TicksPerSecond="10">
  <TargetObject Name="probe" Path="SPATH:MODEL/probe" Pivot="0 0 -3e10"/>
  <Animation Name="approach" Target="TOB:probe">
    <Timeline>0 50 100</Timeline>
    <PosInterpolator Name="path">[b 0 0 0] [b 2e9 0 1e9] [b 3.5e10 0 0]</PosInterpolator>
  </Animation>
</Animdef>
