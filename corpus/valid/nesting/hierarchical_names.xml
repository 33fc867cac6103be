<?xml version="1.0" encoding="UTF-8"?>
<!-- Nested animations addressed by hierarchical names. "door" groups two
     children: "latch" turns the handle, "hinge" (no Target: it inherits
     TOB:door_leaf from its parent) swings the door. Sensors refer to the
     group as ANIM:door and to a child as ANIM:door/hinge. -->
<Animdef TicksPerSecond="10">
  <TargetObject Name="door_leaf" Path="SPATH:MODEL/car/door_left" Pivot="0.9 0 0"/>
  <TargetObject Name="handle" Path="SPATH:MODEL/car/door_left/handle"/>
  <Animation Name="door" Target="TOB:door_leaf" Active="0">
    <Timeline>0 30</Timeline>
    <Animation Name="latch" Target="TOB:handle">
      <Timeline>0 5 10</Timeline>
      <AxisRotInterpolator Name="pull" Modifiers="[v 1 0 0]">0 -25 0</AxisRotInterpolator>
    </Animation>
    <Animation Name="hinge">
      <Timeline>0 10 30</Timeline>
      <AxisRotInterpolator Name="swing" Modifiers="[v 0 1 0]">0 0 70</AxisRotInterpolator>
    </Animation>
  </Animation>
  <Sensor Name="open_door">
    <Condition Target="TOB:handle" Event="ONLCLICK"/>
    <Action Target="ANIM:door" Type="ACTIVATE"/>
  </Sensor>
  <Sensor Name="push_door">
    <Condition Target="TOB:door_leaf" Event="ONLCLICK"/>
    <Action Target="ANIM:door/hinge" Type="RESTART"/>
  </Sensor>
</Animdef>
