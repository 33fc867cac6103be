<?xml version="1.0" encoding="UTF-8"?>
<!-- A quaternion of tiny components, [1e-200 0 0 1e-200]: its length
     underflows to zero, so it cannot be normalised any more than
     [0 0 0 0]. KEY_QUAT_ZERO. -->
<Animdef TicksPerSecond="10">
  <Animation Name="turn" Target="SPATH:MODEL/turret">
    <Timeline>0 20</Timeline>
    <QuatRotInterpolator Name="aim">[1e-200 0 0 1e-200] [0 0.707107 0 0.707107]</QuatRotInterpolator>
  </Animation>
</Animdef>
