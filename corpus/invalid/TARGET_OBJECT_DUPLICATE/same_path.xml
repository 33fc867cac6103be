<?xml version="1.0" encoding="UTF-8"?>
<!-- Two aliases of one segment. HOOPS merges them and keeps the first
     name, so TOB:front_door would not resolve there. TARGET_OBJECT_DUPLICATE
     at the second. -->
<Animdef TicksPerSecond="10">
  <TargetObject Name="door" Path="SPATH:MODEL/house/door" Pivot="0.45 0 0"/>
  <TargetObject Name="front_door" Path="SPATH:MODEL/house/door"/>
  <Animation Name="open" Target="TOB:front_door">
    <Timeline>0 20</Timeline>
    <AxisRotInterpolator Name="swing" Modifiers="[v 0 1 0]">0 90</AxisRotInterpolator>
  </Animation>
</Animdef>
