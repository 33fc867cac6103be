<?xml version="1.0" encoding="UTF-8"?>
<!-- Modifiers on individual timeline entries change the velocity curve, not
     the path: [d 20] holds until tick 20 and jumps, [b 30] and [t 45] give
     smooth timing, [l 60] is linear. -->
<Animdef TicksPerSecond="10">
  <Animation Name="conveyor" Target="SPATH:MODEL/line/crate">
    <Timeline>0 [d 20] [b 30] [t 45] [l 60]</Timeline>
    <PosInterpolator Name="belt">[0 0 0] [1 0 0] [2 0 0] [3 0 0] [4 0 0]</PosInterpolator>
  </Animation>
</Animdef>
