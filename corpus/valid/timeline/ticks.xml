<?xml version="1.0" encoding="UTF-8"?>
<!-- A plain timeline of integer ticks, strictly increasing and unevenly
     spaced: key i of every interpolator belongs to tick i. -->
<Animdef TicksPerSecond="10">
  <Animation Name="hop" Target="SPATH:MODEL/ball">
    <Timeline>0 10 25 40</Timeline>
    <PosInterpolator Name="arc">[0 0 0] [1 2 0] [2 0.5 0] [3 0 0]</PosInterpolator>
    <ScaleInterpolator Name="squash">[1 1 1] [0.9 1.1 0.9] [1 1 1] [1.2 0.8 1.2]</ScaleInterpolator>
  </Animation>
</Animdef>
