<?xml version="1.0" encoding="UTF-8"?>
<!-- ACTIVATE starts an animation or arms a sensor; this one names the
     object to be animated (TOB:valve) instead of the animation.
     TARGET_KIND. -->
<Animdef TicksPerSecond="10">
  <TargetObject Name="valve" Path="SPATH:MODEL/pipe/valve_wheel"/>
  <Animation Name="close" Target="TOB:valve" Active="0">
    <Timeline>0 30</Timeline>
    <AxisRotInterpolator Name="turn">0 720</AxisRotInterpolator>
  </Animation>
  <Sensor Name="shut">
    <Condition Target="TOB:valve" Event="ONLCLICK"/>
    <Action Target="TOB:valve" Type="ACTIVATE"/>
  </Sensor>
</Animdef>
