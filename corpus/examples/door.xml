<?xml version="1.0" encoding="UTF-8"?>
<!-- A swinging door. The door turns about the vertical axis (v 0 1 0)
     through its hinge, the TargetObject's Pivot, from closed (0 degrees) to
     open (90 degrees) in one second; RLoop 1 swings it back, and Loop 1
     repeats that without end. Look at ticks 0 (closed), 5 (45 degrees),
     10 (fully open, rotation y 0.707107) and 20 (closed again). -->
<Animdef TicksPerSecond="10">
  <TargetObject Name="door" Path="SPATH:MODEL/house/front_door" Pivot="[0.45 0 0]"/>
  <Animation Name="swing" Target="TOB:door" Loop="1" RLoop="1">
    <Timeline>0 10</Timeline>
    <AxisRotInterpolator Name="hinge" Modifiers="[v 0 1 0]">0 90</AxisRotInterpolator>
  </Animation>
</Animdef>
