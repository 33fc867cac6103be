<?xml version="1.0" encoding="UTF-8"?>
<!-- Angles in degrees about a common axis; without an axis in Modifiers the
     z axis is used. A pendulum swinging from -30 to 30 degrees and back. -->
<Animdef TicksPerSecond="10">
  <TargetObject Name="pendulum" Path="SPATH:MODEL/clock/pendulum" Pivot="0 -1.2 0"/>
  <Animation Name="swing" Target="TOB:pendulum" Loop="1">
    <Timeline>0 10 20</Timeline>
    <AxisRotInterpolator Name="arc">-30 30 -30</AxisRotInterpolator>
  </Animation>
</Animdef>
