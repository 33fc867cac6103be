<?xml version="1.0" encoding="UTF-8"?>
<!-- The action's target has its ANIM: prefix but no animation name after
     it. TARGET_EMPTY. -->
<Animdef TicksPerSecond="10">
  <Animation Name="blink" Target="SPATH:MODEL/car/indicator" Active="0" Loop="3">
    <Timeline>0 5 10</Timeline>
    <ColorInterpolator Name="amber">[0.3 0.2 0] [1 0.6 0] [0.3 0.2 0]</ColorInterpolator>
  </Animation>
  <Sensor Name="lever">
    <Condition Target="SPATH:MODEL/car/stalk" Event="ONLCLICK"/>
    <Action Target="ANIM:" Type="ACTIVATE"/>
  </Sensor>
</Animdef>
