<?xml version="1.0" encoding="UTF-8"?>
<!-- One definition applied to several objects: "swing" swings the first
     gate; "swing2" and "swing3" are instances of it on their own targets,
     started 5 and 10 ticks later. Instances have no Timeline of their own. -->
<Animdef TicksPerSecond="10">
  <TargetObject Name="gate1" Path="SPATH:MODEL/farm/gate1" Pivot="1 0 0"/>
  <TargetObject Name="gate2" Path="SPATH:MODEL/farm/gate2" Pivot="1 0 0"/>
  <TargetObject Name="gate3" Path="SPATH:MODEL/farm/gate3" Pivot="1 0 0"/>
  <Animation Name="swing" Target="TOB:gate1">
    <Timeline>0 10 20</Timeline>
    <AxisRotInterpolator Name="hinge" Modifiers="[v 0 1 0]">0 60 0</AxisRotInterpolator>
  </Animation>
  <Animation Name="swing2" Target="TOB:gate2" InstanceOf="swing" Delay="5"/>
  <Animation Name="swing3" Target="TOB:gate3" InstanceOf="swing" Delay="10"/>
</Animdef>
