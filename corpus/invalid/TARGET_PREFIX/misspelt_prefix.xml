<?xml version="1.0" encoding="UTF-8"?>
<!-- The click condition's target is written "TBO:" instead of "TOB:".
     TARGET_PREFIX, suggesting TOB:button. -->
<Animdef TicksPerSecond="10">
  <TargetObject Name="button" Path="SPATH:MODEL/panel/button"/>
  <Animation Name="press" Target="TOB:button" Active="0">
    <Timeline>0 2 4</Timeline>
    <PosInterpolator Name="travel">[0 0 0] [0 0 -0.005] [0 0 0]</PosInterpolator>
  </Animation>
  <Sensor Name="on_press">
    <Condition Target="TBO:button" Event="ONLCLICK"/>
    <Action Target="ANIM:press" Type="RESTART"/>
  </Sensor>
</Animdef>
