<?xml version="1.0" encoding="UTF-8"?>
<!-- Delay: each domino starts falling 3 ticks after the one before it. The
     delay is applied once, before the first cycle. -->
<Animdef TicksPerSecond="10">
  <Animation Name="d1" Target="SPATH:MODEL/dominoes/d1">
    <Timeline>0 6</Timeline>
    <AxisRotInterpolator Name="fall" Modifiers="v 1 0 0">0 80</AxisRotInterpolator>
  </Animation>
  <Animation Name="d2" Target="SPATH:MODEL/dominoes/d2" Delay="3">
    <Timeline>0 6</Timeline>
    <AxisRotInterpolator Name="fall" Modifiers="v 1 0 0">0 80</AxisRotInterpolator>
  </Animation>
  <Animation Name="d3" Target="SPATH:MODEL/dominoes/d3" Delay="6">
    <Timeline>0 6</Timeline>
    <AxisRotInterpolator Name="fall" Modifiers="v 1 0 0">0 80</AxisRotInterpolator>
  </Animation>
</Animdef>
