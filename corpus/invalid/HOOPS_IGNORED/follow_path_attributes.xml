<?xml version="1.0" encoding="UTF-8"?>
<!-- FollowPath turns the local x axis (Direction) along the path. HOOPS
     follows a path only on keys marked f or fl, always with the local y axis,
     so there the train does not turn. -->
<Animdef>
  <Animation Name="ride" Target="SPATH:MODEL/train">
    <Timeline>0 10 20</Timeline>
    <PosInterpolator Name="rails" FollowPath="1" Direction="1 0 0">[0 0 0] [1 0 1] [2 0 0]</PosInterpolator>
  </Animation>
</Animdef>
