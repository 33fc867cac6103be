<?xml version="1.0" encoding="UTF-8"?>
<!-- A user-defined action type, prefixed with "$" as the specification
     recommends: players that do not know it quietly disregard it. The
     second action's Delay attribute postpones it by 10 ticks, so the robot
     waves after the greeting. -->
<Animdef TicksPerSecond="10">
  <Animation Name="wave" Target="SPATH:MODEL/robot/hand" Active="0">
    <Timeline>0 5 10 15</Timeline>
    <AxisRotInterpolator Name="wrist">0 30 -30 0</AxisRotInterpolator>
  </Animation>
  <Sensor Name="greet">
    <Condition Target="SPATH:MODEL/robot" Event="ONLCLICK"/>
    <Action Type="$play_sound" Value="sounds/hello.wav"/>
    <Action Target="ANIM:wave" Type="ACTIVATE" Delay="10"/>
  </Sensor>
</Animdef>
