<?xml version="1.0" encoding="UTF-8"?>
<!-- The second key is written as an axis and an angle in degrees
     ([0 1 0 90]: 90 degrees about y) instead of a quaternion
     ([0 0.707107 0 0.707107]); read as [x y z w] its length is 90, not 1.
     KEY_QUAT_NOT_UNIT, a warning, made an error by the .args. -->
<Animdef TicksPerSecond="10">
  <Animation Name="turn" Target="SPATH:MODEL/turret">
    <Timeline>0 20</Timeline>
    <QuatRotInterpolator Name="aim">[0 0 0 1] [0 1 0 90]</QuatRotInterpolator>
  </Animation>
</Animdef>
