<?xml version="1.0" encoding="UTF-8"?>
<!-- ONLCLICK on a target object: clicking the lid opens the box. IdleOnly 1
     makes the click count only while the lid is in no running animation,
     so clicks during the opening are ignored. -->
<Animdef TicksPerSecond="10">
  <TargetObject Name="lid" Path="SPATH:MODEL/box/lid" Pivot="0 0 -0.2"/>
  <Animation Name="open_lid" Target="TOB:lid" Active="0">
    <Timeline>0 15</Timeline>
    <AxisRotInterpolator Name="hinge" Modifiers="[v 1 0 0]">0 -100</AxisRotInterpolator>
  </Animation>
  <Sensor Name="lid_click">
    <Condition Target="TOB:lid" Event="ONLCLICK" IdleOnly="1"/>
    <Action Target="ANIM:open_lid" Type="ACTIVATE"/>
  </Sensor>
</Animdef>
