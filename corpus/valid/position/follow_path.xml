<?xml version="1.0" encoding="UTF-8"?>
<!-- Follow path. The train turns along its keys through FollowPath with its
     local x axis as Direction; the car uses f (spline) and fl (linear)
     keys, which follow the path themselves. -->
<Animdef TicksPerSecond="10">
  <Animation Name="train" Target="SPATH:MODEL/track/train" Loop="1">
    <Timeline>0 20 40 60 80</Timeline>
    <PosInterpolator Name="rails" Modifiers="b" FollowPath="1" Direction="[1 0 0]">[0 0 0] [10 0 5] [20 0 0] [10 0 -5] [0 0 0]</PosInterpolator>
  </Animation>
  <Animation Name="car" Target="SPATH:MODEL/road/car">
    <Timeline>0 20 40 60</Timeline>
    <PosInterpolator Name="street" FollowPath="0">[f 0 0 0] [f 5 0 2] [fl 10 0 0] [15 0 0]</PosInterpolator>
  </Animation>
</Animdef>
