<?xml version="1.0" encoding="UTF-8"?>
<!-- A top-level animation with a position interpolator and no Target,
     neither its own nor from an enclosing TargetObject: nothing would move.
     ANIMATION_NO_TARGET. -->
<Animdef TicksPerSecond="10">
  <Animation Name="slide">
    <Timeline>0 10</Timeline>
    <PosInterpolator Name="out">[0 0 0] [0 0 0.4]</PosInterpolator>
  </Animation>
</Animdef>
