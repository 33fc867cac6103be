<?xml version="1.0" encoding="UTF-8"?>
<!-- A rotation written as three numbers, as if it were Euler angles, in a
     QuatRotInterpolator: quaternion keys are [x y z w], four numbers.
     KEY_ARITY. -->
<Animdef TicksPerSecond="10">
  <Animation Name="turn" Target="SPATH:MODEL/turret">
    <Timeline>0 20</Timeline>
    <QuatRotInterpolator Name="aim">[0 0 0 1] [0 90 0]</QuatRotInterpolator>
  </Animation>
</Animdef>
