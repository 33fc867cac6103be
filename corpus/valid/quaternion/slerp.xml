<?xml version="1.0" encoding="UTF-8"?>
<!-- Quaternion keys [x y z w], w last, interpolated by SLERP: a quarter turn
     about x, then a quarter turn about y. l asks for SLERP explicitly. -->
<Animdef TicksPerSecond="10">
  <Animation Name="tumble" Target="SPATH:MODEL/dice">
    <Timeline>0 10 20</Timeline>
    <QuatRotInterpolator Name="roll">[0 0 0 1] [l 0.707107 0 0 0.707107] [0.5 0.5 0.5 0.5]</QuatRotInterpolator>
  </Animation>
</Animdef>
