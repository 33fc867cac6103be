<?xml version="1.0" encoding="UTF-8"?>
<!-- A parameterised TCB modifier on a timeline entry: [[t 0.5 0 -0.5] 30]
     sets tension, continuity and bias of the velocity curve at tick 30. -->
<Animdef TicksPerSecond="10">
  <Animation Name="glide" Target="SPATH:MODEL/glider">
    <Timeline>0 [[t 0.5 0 -0.5] 30] 60</Timeline>
    <PosInterpolator Name="flight">[0 0 0] [5 1 0] [10 0 0]</PosInterpolator>
  </Animation>
</Animdef>
