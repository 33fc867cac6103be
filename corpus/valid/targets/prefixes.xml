<?xml version="1.0" encoding="UTF-8"?>
<!-- The four kinds of animation target: a segment path (SPATH), a
     TargetObject alias (TOB), an HSF tag index (TID) and a HOOPS key (HKEY). -->
<Animdef TicksPerSecond="10">
  <TargetObject Name="gear" Path="SPATH:MODEL/gearbox/gear1" Pivot="0 0 0"/>
  <Animation Name="by_path" Target="SPATH:MODEL/gearbox/shaft">
    <Timeline>0 40</Timeline>
    <AxisRotInterpolator Name="turn">0 720</AxisRotInterpolator>
  </Animation>
  <Animation Name="by_alias" Target="TOB:gear">
    <Timeline>0 40</Timeline>
    <AxisRotInterpolator Name="turn">0 -360</AxisRotInterpolator>
  </Animation>
  <Animation Name="by_tag" Target="TID:17">
    <Timeline>0 40</Timeline>
    <PosInterpolator Name="push">[0 0 0] [0.1 0 0]</PosInterpolator>
  </Animation>
  <Animation Name="by_key" Target="HKEY:4711">
    <Timeline>0 40</Timeline>
    <ScaleInterpolator Name="grow">[1 1 1] [1.2 1.2 1.2]</ScaleInterpolator>
  </Animation>
</Animdef>
