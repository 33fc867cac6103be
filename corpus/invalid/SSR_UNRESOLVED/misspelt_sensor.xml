<?xml version="1.0" encoding="UTF-8"?>
<!-- The switch arms SSR:alarms, but the sensor is called "alarm".
     SSR_UNRESOLVED, suggesting alarm. -->
<Animdef TicksPerSecond="10">
  <Animation Name="siren" Target="SPATH:MODEL/tower/siren" Active="0" Loop="1">
    <Timeline>0 5 10</Timeline>
    <ColorInterpolator Name="flash">[1 0 0] [0.2 0 0] [1 0 0]</ColorInterpolator>
  </Animation>
  <Sensor Name="alarm" Active="0">
    <Condition Target="SPATH:MODEL/tower/door" Event="ONMOUSEENTER"/>
    <Action Target="ANIM:siren" Type="ACTIVATE"/>
  </Sensor>
  <Sensor Name="key">
    <Condition Target="SPATH:MODEL/tower/key_switch" Event="ONLCLICK"/>
    <Action Target="SSR:alarms" Type="ACTIVATE"/>
  </Sensor>
</Animdef>
