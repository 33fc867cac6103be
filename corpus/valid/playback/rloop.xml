<?xml version="1.0" encoding="UTF-8"?>
<!-- RLoop 1: after reaching the end the animation plays backwards to the
     start, then forwards again: a swinging saloon door, four times, and a
     wiper going back and forth forever. -->
<Animdef TicksPerSecond="10">
  <TargetObject Name="saloon" Path="SPATH:MODEL/saloon/door" Pivot="0.4 0 0"/>
  <Animation Name="swing" Target="TOB:saloon" Loop="4" RLoop="1">
    <Timeline>0 8</Timeline>
    <AxisRotInterpolator Name="hinge" Modifiers="[v 0 1 0]">-60 60</AxisRotInterpolator>
  </Animation>
  <Animation Name="wiper" Target="SPATH:MODEL/car/wiper" Loop="1" RLoop="1">
    <Timeline>0 6</Timeline>
    <AxisRotInterpolator Name="sweep">0 110</AxisRotInterpolator>
  </Animation>
</Animdef>
