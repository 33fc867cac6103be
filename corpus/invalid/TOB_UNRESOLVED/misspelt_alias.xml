<?xml version="1.0" encoding="UTF-8"?>
<!-- TOB:wheel_1 names no TargetObject: the alias is called "wheel1".
     TOB_UNRESOLVED, suggesting wheel1. -->
<Animdef TicksPerSecond="10">
  <TargetObject Name="wheel1" Path="SPATH:MODEL/cart/wheel1"/>
  <Animation Name="roll" Target="TOB:wheel_1" Loop="1">
    <Timeline>0 20</Timeline>
    <AxisRotInterpolator Name="spin" Modifiers="[v 1 0 0]">0 360</AxisRotInterpolator>
  </Animation>
</Animdef>
