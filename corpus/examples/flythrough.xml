<?xml version="1.0" encoding="UTF-8"?>
<!-- A camera fly-through. SPATH:SCENE/POSITION is the camera role that
     moves the camera of the scene: a PosInterpolator with spline keys (b)
     flies it on a smooth curve over the model, and a QuatRotInterpolator
     with squad keys (b, as its Modifiers default) turns it smoothly, a
     quarter turn about y every 10 ticks. Look at ticks 0 (start, at
     [0 2 10], no rotation), 10 (over the corner, [8 4 8], 90 degrees),
     20 (the far side, [10 3 0], 180 degrees, rotation y 1) and 5 (between
     keys: the spline and squad curves, not straight lines). -->
<Animdef TicksPerSecond="10">
  <Animation Name="flight" Target="SPATH:SCENE/POSITION">
    <Timeline>0 10 20 30</Timeline>
    <PosInterpolator Name="path">[b 0 2 10] [b 8 4 8] [b 10 3 0] [b 6 2 -6]</PosInterpolator>
    <QuatRotInterpolator Name="heading" Modifiers="b">[0 0 0 1] [0 0.707107 0 0.707107] [0 1 0 0] [0 0.923880 0 -0.382683]</QuatRotInterpolator>
  </Animation>
</Animdef>
