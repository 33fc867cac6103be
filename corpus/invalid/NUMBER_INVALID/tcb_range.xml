<?xml version="1.0" encoding="UTF-8"?>
<!-- Kochanek-Bartels parameters written as percentages: tension 80 and a
     timeline entry's bias 50 are beyond -10..10 (the useful range is -1..1;
     larger ones scale the tangents into overflow). NUMBER_INVALID. -->
<Animdef TicksPerSecond="10">
  <Animation Name="drone" Target="SPATH:MODEL/drone">
    <Timeline>0 [[t 0 0 50] 10] 20 30</Timeline>
    <PosInterpolator Name="route">[t 0 0 0] [[t 80 0 0] 2 1 0] [[t 0 -0.25 0.5] 4 0 1] [6 0 0]</PosInterpolator>
  </Animation>
</Animdef>
