<?xml version="1.0" encoding="UTF-8"?>
<!-- Delays written in milliseconds at TicksPerSecond="1000", for a start
     after about five weeks: 3000000000 ticks is beyond the largest time,
     2^31 - 1 ticks, for the Animdef's Delay as for an Animation's.
     TICK_RANGE. -->
<Animdef TicksPerSecond="1000" Delay="3000000000">
  <Animation Name="sunrise" Target="SPATH:MODEL/sky/sun" Delay="3000000000">
    <Timeline>0 60000</Timeline>
    <PosInterpolator Name="rise">[0 -10 0] [0 40 0]</PosInterpolator>
  </Animation>
</Animdef>
