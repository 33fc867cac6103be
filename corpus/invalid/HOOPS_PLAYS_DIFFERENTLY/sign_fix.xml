<?xml version="1.0" encoding="UTF-8"?>
<!-- The second key lies in the opposite hemisphere of the first. HOOPS negates
     it by replacing the key, which drops its l: there the segment that
     starts at it is squad, not SLERP. -->
<Animdef>
  <Animation Name="flip" Target="SPATH:MODEL/coin">
    <Timeline>0 10 20</Timeline>
    <QuatRotInterpolator Name="toss">[l 0 0 0 1] [l -0.7071068 0 0 -0.7071068] [l 1 0 0 0]</QuatRotInterpolator>
  </Animation>
</Animdef>
