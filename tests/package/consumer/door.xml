<?xml version="1.0" encoding="UTF-8"?>
<Animdef TicksPerSecond="10">
  <TargetObject Name="door" Path="SPATH:MODEL/house/door"/>
  <Animation Name="open" Target="TOB:door">
    <Timeline>0 10</Timeline>
    <PosInterpolator Name="slide">[0 0 0] [2 0 0]</PosInterpolator>
  </Animation>
</Animdef>
