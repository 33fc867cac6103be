<?xml version="1.0" encoding="UTF-8"?>
<!-- Angles do not wrap: 0 to 360 is one full turn, repeated forever
     (Loop 1), about an oblique axis. -->
<Animdef TicksPerSecond="20">
  <Animation Name="fan" Target="SPATH:MODEL/ceiling/fan/blades" Loop="1">
    <Timeline>0 20</Timeline>
    <AxisRotInterpolator Name="spin" Modifiers="[v 0 0.995 0.0998]">0 360</AxisRotInterpolator>
  </Animation>
</Animdef>
