<?xml version="1.0" encoding="UTF-8"?>
<!-- Discrete keys: d holds the value and jumps at the next key, like the
     hand of a station clock moving from mark to mark. -->
<Animdef TicksPerSecond="10">
  <Animation Name="tick" Target="SPATH:MODEL/board/marker">
    <Timeline>0 10 20 30</Timeline>
    <PosInterpolator Name="steps" Modifiers="d">[0 0 0] [1 0 0] [2 0 0] [3 0 0]</PosInterpolator>
  </Animation>
  <Animation Name="jump" Target="SPATH:MODEL/board/token">
    <Timeline>0 10 20</Timeline>
    <PosInterpolator Name="hops">[d 0 0 0] [d 0 0 1] [0 0 2]</PosInterpolator>
  </Animation>
</Animdef>
