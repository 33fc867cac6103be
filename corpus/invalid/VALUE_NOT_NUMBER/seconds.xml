<?xml version="1.0" encoding="UTF-8"?>
<!-- ACTIVATE's Value is a delay in ticks, an integer; "0.5s" is written in
     seconds. With TicksPerSecond 10 it should be 5. VALUE_NOT_NUMBER. -->
<Animdef TicksPerSecond="10">
  <Animation Name="launch" Target="SPATH:MODEL/pad/rocket" Active="0">
    <Timeline>0 100</Timeline>
    <PosInterpolator Name="climb">[0 0 0] [[ea] 0 200 0]</PosInterpolator>
  </Animation>
  <Sensor Name="ignition">
    <Condition Target="SPATH:MODEL/pad/button" Event="ONLCLICK"/>
    <Action Target="ANIM:launch" Type="ACTIVATE" Value="0.5s"/>
  </Sensor>
</Animdef>
