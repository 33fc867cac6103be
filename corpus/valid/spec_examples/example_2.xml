<?xml version="1.0" encoding="UTF-8"?>
<!-- The specification's second timeline example: the same four ticks
     (0 2 8 12) with eight rotation values, a multiple of the timeline (two
     keys per tick). Key j sits at timeline position j/2: 20 degrees at
     0.1 s, 40 degrees at 0.2 s. The specification's claim that it reaches
     180 degrees is not consistent with its values (DECISIONS section 4);
     the last keys extend the last interval. -->
<Animdef TicksPerSecond="10">
  <Animation Name="example2" Target="SPATH:MODEL/object">
    <Timeline>0 2 8 12</Timeline>
    <AxisRotInterpolator Name="rotation">0 20 40 60 80 100 120 140</AxisRotInterpolator>
  </Animation>
</Animdef>
