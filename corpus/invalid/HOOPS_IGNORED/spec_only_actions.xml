<?xml version="1.0" encoding="UTF-8"?>
<!-- The specification's actions RESET, RESTART, INFOTEXT and LOADURL. HOOPS
     implements none of them and silently does nothing. -->
<Animdef>
  <Animation Name="belt" Target="SPATH:MODEL/belt" Active="0">
    <Timeline>0 30</Timeline>
    <PosInterpolator Name="run">[0 0 0] [3 0 0]</PosInterpolator>
  </Animation>
  <Sensor Name="controls">
    <Condition Target="SPATH:MODEL/panel/reset" Event="ONLCLICK"/>
    <Action Target="ANIM:belt" Type="RESET"/>
    <Action Target="ANIM:belt" Type="RESTART"/>
    <Action Type="INFOTEXT" Value="The belt starts again"/>
    <Action Type="LOADURL" Value="https://example.com/belt.html"/>
  </Sensor>
</Animdef>
