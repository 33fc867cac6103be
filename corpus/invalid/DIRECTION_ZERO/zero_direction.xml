<?xml version="1.0" encoding="UTF-8"?>
<!-- Follow path with Direction="0 0 0": the local axis to turn along the
     path has no direction. DIRECTION_ZERO. -->
<Animdef TicksPerSecond="10">
  <Animation Name="train" Target="SPATH:MODEL/track/train">
    <Timeline>0 20 40</Timeline>
    <PosInterpolator Name="rails" Modifiers="b" FollowPath="1" Direction="0 0 0">[0 0 0] [10 0 5] [20 0 0]</PosInterpolator>
  </Animation>
</Animdef>
