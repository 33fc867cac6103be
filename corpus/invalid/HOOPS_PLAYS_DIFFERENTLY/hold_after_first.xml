<?xml version="1.0" encoding="UTF-8"?>
<!-- A star key in the middle keeps the previous value here. HOOPS honours it
     only on the first key and moves the box to the origin at tick 10. -->
<Animdef>
  <Animation Name="raise" Target="SPATH:MODEL/box">
    <Timeline>0 10 20 30</Timeline>
    <PosInterpolator Name="lift">[0 0 0] [0 1 0] * [0 2 0]</PosInterpolator>
  </Animation>
</Animdef>
