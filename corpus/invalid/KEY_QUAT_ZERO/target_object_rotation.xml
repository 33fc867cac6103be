<?xml version="1.0" encoding="UTF-8"?>
<!-- A TargetObject's Rotation is a quaternion too; "0 0 0 0" is no
     rotation at all (the identity is 0 0 0 1). KEY_QUAT_ZERO. -->
<Animdef TicksPerSecond="10">
  <TargetObject Name="lid" Path="SPATH:MODEL/box/lid" Rotation="0 0 0 0"/>
  <Animation Name="open" Target="TOB:lid">
    <Timeline>0 10</Timeline>
    <AxisRotInterpolator Name="hinge" Modifiers="[v 1 0 0]">0 100</AxisRotInterpolator>
  </Animation>
</Animdef>
