<?xml version="1.0" encoding="UTF-8"?>
<!-- ACTIVATE and DEACTIVATE on sensors (SSR:): the lock switch disarms the
     door sensor, the unlock switch arms it again. -->
<Animdef TicksPerSecond="10">
  <Animation Name="slide" Target="SPATH:MODEL/shop/door" Active="0">
    <Timeline>0 10 40 50</Timeline>
    <PosInterpolator Name="open">[0 0 0] [1 0 0] [1 0 0] [0 0 0]</PosInterpolator>
  </Animation>
  <Sensor Name="door_sensor">
    <Condition Target="SPATH:MODEL/shop/mat" Event="ONMOUSEENTER"/>
    <Action Target="ANIM:slide" Type="RESTART"/>
  </Sensor>
  <Sensor Name="lock">
    <Condition Target="SPATH:MODEL/shop/lock" Event="ONLCLICK"/>
    <Action Target="SSR:door_sensor" Type="DEACTIVATE"/>
  </Sensor>
  <Sensor Name="unlock">
    <Condition Target="SPATH:MODEL/shop/unlock" Event="ONLCLICK"/>
    <Action Target="SSR:door_sensor" Type="ACTIVATE"/>
  </Sensor>
</Animdef>
