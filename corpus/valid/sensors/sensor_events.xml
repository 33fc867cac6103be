<?xml version="1.0" encoding="UTF-8"?>
<!-- Sensor events. "arm" (Active 0) is activated by a click on the key
     switch and, with Delay 20, responds 20 ticks later. ONSENSORACTIVATED
     on SSR:arm starts the beacon; ONSENSORACTIVE, a level condition (Invert
     0), shows the hint only while "arm" is active. -->
<Animdef TicksPerSecond="10">
  <Animation Name="beacon" Target="SPATH:MODEL/panel/beacon" Active="0" Loop="1">
    <Timeline>0 4 8</Timeline>
    <ColorInterpolator Name="flash">[1 0.5 0] [0.2 0.1 0] [1 0.5 0]</ColorInterpolator>
  </Animation>
  <Animation Name="launch" Target="SPATH:MODEL/panel/rocket" Active="0">
    <Timeline>0 50</Timeline>
    <PosInterpolator Name="up">[0 0 0] [[ea] 0 30 0]</PosInterpolator>
  </Animation>
  <Sensor Name="arm" Active="0" Delay="20">
    <Condition Target="SPATH:MODEL/panel/big_button" Event="ONLCLICK"/>
    <Action Target="ANIM:launch" Type="ACTIVATE"/>
  </Sensor>
  <Sensor Name="key_switch" Active="1">
    <Condition Target="SPATH:MODEL/panel/key" Event="ONLCLICK"/>
    <Action Target="SSR:arm" Type="ACTIVATE"/>
  </Sensor>
  <Sensor Name="armed_light">
    <Condition Target="SSR:arm" Event="ONSENSORACTIVATED"/>
    <Action Target="ANIM:beacon" Type="ACTIVATE"/>
  </Sensor>
  <Sensor Name="armed_hint">
    <Condition Target="SPATH:MODEL/panel/big_button" Event="ONMOUSEENTER"/>
    <Condition Target="SSR:arm" Event="ONSENSORACTIVE" Invert="0"/>
    <Action Type="INFOTEXT" Value="Armed: click to launch"/>
  </Sensor>
</Animdef>
