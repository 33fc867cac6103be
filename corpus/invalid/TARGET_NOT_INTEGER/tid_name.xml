<?xml version="1.0" encoding="UTF-8"?>
<!-- TID: takes an HSF tag index, an integer; "gear" is a name (a
     TargetObject would be written TOB:gear). TARGET_NOT_INTEGER. -->
<Animdef TicksPerSecond="10">
  <Animation Name="turn" Target="TID:gear" Loop="1">
    <Timeline>0 40</Timeline>
    <AxisRotInterpolator Name="spin">0 360</AxisRotInterpolator>
  </Animation>
</Animdef>
