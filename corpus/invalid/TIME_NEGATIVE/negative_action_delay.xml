<?xml version="1.0" encoding="UTF-8"?>
<!-- An action with Delay="-10": an action cannot run before the sensor
     fires. TIME_NEGATIVE. -->
<Animdef TicksPerSecond="10">
  <Animation Name="wave" Target="SPATH:MODEL/robot/hand" Active="0">
    <Timeline>0 5 10 15</Timeline>
    <AxisRotInterpolator Name="wrist">0 30 -30 0</AxisRotInterpolator>
  </Animation>
  <Sensor Name="greet">
    <Condition Target="SPATH:MODEL/robot" Event="ONLCLICK"/>
    <Action Target="ANIM:wave" Type="ACTIVATE" Delay="-10"/>
  </Sensor>
</Animdef>
