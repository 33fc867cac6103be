<?xml version="1.0" encoding="UTF-8"?>
<!-- Chaining animations with ONANIMFINISHED: when "lower" has finished,
     the sensor starts "weld"; when "weld" has finished, "raise" starts. -->
<Animdef TicksPerSecond="10">
  <Animation Name="lower" Target="SPATH:MODEL/cell/welder">
    <Timeline>0 20</Timeline>
    <PosInterpolator Name="down">[0 1 0] [0 0.2 0]</PosInterpolator>
  </Animation>
  <Animation Name="weld" Target="SPATH:MODEL/cell/welder/tip" Active="0">
    <Timeline>0 5 10</Timeline>
    <ColorInterpolator Name="spark" Type="all">[0.2 0.2 0.2] [1 1 0.8] [0.2 0.2 0.2]</ColorInterpolator>
  </Animation>
  <Animation Name="raise" Target="SPATH:MODEL/cell/welder" Active="0">
    <Timeline>0 20</Timeline>
    <PosInterpolator Name="up">[0 0.2 0] [0 1 0]</PosInterpolator>
  </Animation>
  <Sensor Name="after_lower">
    <Condition Target="ANIM:lower" Event="ONANIMFINISHED"/>
    <Action Target="ANIM:weld" Type="ACTIVATE"/>
  </Sensor>
  <Sensor Name="after_weld">
    <Condition Target="ANIM:weld" Event="ONANIMFINISHED"/>
    <Action Target="ANIM:raise" Type="ACTIVATE"/>
  </Sensor>
</Animdef>
