<?xml version="1.0" encoding="UTF-8"?>
<!-- A nested animation without a Target inherits its parent's, together
     with every other parameter it does not set: "wobble" rotates the
     platform that "lift" raises, and loops like its parent. -->
<Animdef TicksPerSecond="10">
  <TargetObject Name="platform" Path="SPATH:MODEL/stage/platform" Pivot="0 0 0"/>
  <Animation Name="lift" Target="TOB:platform" Loop="2">
    <Timeline>0 20 40</Timeline>
    <PosInterpolator Name="up">[0 0 0] [0 1 0] [0 0 0]</PosInterpolator>
    <Animation Name="wobble">
      <Timeline>0 10 20 30 40</Timeline>
      <QuatRotInterpolator Name="tilt">[0 0 0 1] [0.043619 0 0 0.999048] [0 0 0 1] [-0.043619 0 0 0.999048] [0 0 0 1]</QuatRotInterpolator>
    </Animation>
  </Animation>
</Animdef>
