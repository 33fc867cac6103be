<?xml version="1.0" encoding="UTF-8"?>
<!-- Per-axis scale factors [sx sy sz]: a heart beat that grows, shrinks and
     settles, interpolated per component. -->
<Animdef TicksPerSecond="10">
  <TargetObject Name="heart" Path="SPATH:MODEL/heart" Pivot="0 0.2 0"/>
  <Animation Name="beat" Target="TOB:heart" Loop="1">
    <Timeline>0 2 4 10</Timeline>
    <ScaleInterpolator Name="pulse">[1 1 1] [1.15 1.15 1.15] [0.95 0.95 0.95] [1 1 1]</ScaleInterpolator>
  </Animation>
</Animdef>
