<?xml version="1.0" encoding="UTF-8"?>
<!-- The first key [0 0 0 0] was meant as "no rotation", but the zero
     quaternion is no rotation at all; the identity is [0 0 0 1].
     KEY_QUAT_ZERO. -->
<Animdef TicksPerSecond="10">
  <Animation Name="turn" Target="SPATH:MODEL/turret">
    <Timeline>0 20</Timeline>
    <QuatRotInterpolator Name="aim">[0 0 0 0] [0 0.707107 0 0.707107]</QuatRotInterpolator>
  </Animation>
</Animdef>
