<?xml version="1.0" encoding="UTF-8"?>
<!-- ONANIMRUNNING is a level condition, combined with an edge: a click on
     the fan stops it while it runs, and (Invert 1: while it does not run) a
     click on the switch starts it. -->
<Animdef TicksPerSecond="10">
  <Animation Name="fan" Target="SPATH:MODEL/desk/fan/rotor" Loop="1">
    <Timeline>0 5</Timeline>
    <AxisRotInterpolator Name="spin" Modifiers="[v 0 0 1]">0 360</AxisRotInterpolator>
  </Animation>
  <Sensor Name="stop_fan">
    <Condition Target="SPATH:MODEL/desk/fan" Event="ONLCLICK"/>
    <Condition Target="ANIM:fan" Event="ONANIMRUNNING"/>
    <Action Target="ANIM:fan" Type="DEACTIVATE"/>
  </Sensor>
  <Sensor Name="start_fan">
    <Condition Target="SPATH:MODEL/desk/switch" Event="ONLCLICK"/>
    <Condition Target="ANIM:fan" Event="ONANIMRUNNING" Invert="1"/>
    <Action Target="ANIM:fan" Type="CONTINUE"/>
  </Sensor>
</Animdef>
