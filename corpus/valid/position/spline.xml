<?xml version="1.0" encoding="UTF-8"?>
<!-- A smooth path: b keys are a Hermite spline with automatic tangents. The
     second interpolator sets b once, as its Modifiers default, for all its
     keys. -->
<Animdef TicksPerSecond="10">
  <Animation Name="bee" Target="SPATH:MODEL/garden/bee" Loop="1">
    <Timeline>0 10 20 30 40</Timeline>
    <PosInterpolator Name="flight">[b 0 1 0] [b 1 1.5 1] [b 2 1 0] [b 1 0.5 -1] [b 0 1 0]</PosInterpolator>
  </Animation>
  <Animation Name="butterfly" Target="SPATH:MODEL/garden/butterfly" Loop="1">
    <Timeline>0 10 20 30 40</Timeline>
    <PosInterpolator Name="flight" Modifiers="b">[0 2 0] [1 2.5 1] [2 2 0] [1 1.5 -1] [0 2 0]</PosInterpolator>
  </Animation>
</Animdef>
