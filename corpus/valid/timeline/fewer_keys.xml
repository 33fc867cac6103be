<?xml version="1.0" encoding="UTF-8"?>
<!-- Interpolators with fewer keys than the timeline has ticks (m smaller
     than n): the trailing ticks are unused by that interpolator. The
     position uses all four ticks, the colour only the first two. -->
<Animdef TicksPerSecond="10">
  <Animation Name="signal" Target="SPATH:MODEL/crossing/arm">
    <Timeline>0 10 20 30</Timeline>
    <PosInterpolator Name="lower">[0 1 0] [0 0.6 0] [0 0.3 0] [0 0 0]</PosInterpolator>
    <ColorInterpolator Name="lamp">[0 1 0] [1 0 0]</ColorInterpolator>
  </Animation>
</Animdef>
