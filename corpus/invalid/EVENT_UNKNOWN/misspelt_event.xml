<?xml version="1.0" encoding="UTF-8"?>
<!-- "ONMOUSEOVER" is not an event; the pointer entering a target is
     ONMOUSEENTER. HOOPS silently drops the condition. EVENT_UNKNOWN. -->
<Animdef TicksPerSecond="10">
  <Animation Name="highlight" Target="SPATH:MODEL/map/region" Active="0">
    <Timeline>0 3</Timeline>
    <ColorInterpolator Name="tint">[0.6 0.6 0.6] [0.3 0.6 1]</ColorInterpolator>
  </Animation>
  <Sensor Name="hover">
    <Condition Target="SPATH:MODEL/map/region" Event="ONMOUSEOVER"/>
    <Action Target="ANIM:highlight" Type="RESTART"/>
  </Sensor>
</Animdef>
