<?xml version="1.0" encoding="UTF-8"?>
<!-- A sensor's Delay, an action's Delay and ACTIVATE's Value (a delay
     too) are times in ticks, below 2^31. TICK_RANGE. -->
<Animdef TicksPerSecond="10">
  <Animation Name="open" Target="SPATH:MODEL/box/lid" Active="0">
    <Timeline>0 10</Timeline>
    <AxisRotInterpolator Name="hinge" Modifiers="[v 1 0 0]">0 100</AxisRotInterpolator>
  </Animation>
  <Sensor Name="press" Delay="2147483648">
    <Condition Target="SPATH:MODEL/box/button" Event="ONLCLICK"/>
    <Action Target="ANIM:open" Type="ACTIVATE" Value="9999999999"/>
    <Action Target="ANIM:open" Type="CONTINUE" Delay="4294967296"/>
  </Sensor>
</Animdef>
