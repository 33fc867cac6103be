<?xml version="1.0" encoding="UTF-8"?>
<!-- The second position key has two numbers, [2 0]: the z coordinate is
     missing. Position keys are [x y z]. KEY_ARITY. -->
<Animdef TicksPerSecond="10">
  <Animation Name="slide" Target="SPATH:MODEL/drawer">
    <Timeline>0 10 20</Timeline>
    <PosInterpolator Name="out">[0 0 0] [2 0] [2 0 0.4]</PosInterpolator>
  </Animation>
</Animdef>
