<?xml version="1.0" encoding="UTF-8"?>
<!-- AccelTime on a grouping animation, which has no Timeline of its own:
     2^31 ticks is out of range where it is written (TICK_RANGE); the child
     that inherits it cannot fit it either (ACCEL_DECEL_TOO_LONG). -->
<Animdef TicksPerSecond="10">
  <Animation Name="crane" AccelTime="2147483648">
    <Animation Name="arm" Target="SPATH:MODEL/crane/arm">
      <Timeline>0 50</Timeline>
      <AxisRotInterpolator Name="swing" Modifiers="[v 0 1 0]">0 120</AxisRotInterpolator>
    </Animation>
  </Animation>
</Animdef>
