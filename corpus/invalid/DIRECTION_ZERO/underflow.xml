<?xml version="1.0" encoding="UTF-8"?>
<!-- Direction="0 1e-170 0" is too short to give a direction: its length
     underflows to zero. DIRECTION_ZERO. -->
<Animdef TicksPerSecond="10">
  <Animation Name="train" Target="SPATH:MODEL/track/train">
    <Timeline>0 20 40</Timeline>
    <PosInterpolator Name="rails" Modifiers="b" FollowPath="1" Direction="0 1e-170 0">[0 0 0] [10 0 5] [20 0 0]</PosInterpolator>
  </Animation>
</Animdef>
