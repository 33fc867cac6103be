<?xml version="1.0" encoding="UTF-8"?>
<!-- AccelTime 40 and DecelTime 30 on an animation of 60 ticks: speeding up
     and slowing down would overlap. ACCEL_DECEL_TOO_LONG. -->
<Animdef TicksPerSecond="10">
  <Animation Name="tram" Target="SPATH:MODEL/city/tram" AccelTime="40" DecelTime="30">
    <Timeline>0 20 40 60</Timeline>
    <PosInterpolator Name="track">[0 0 0] [20 0 0] [40 0 0] [60 0 0]</PosInterpolator>
  </Animation>
</Animdef>
