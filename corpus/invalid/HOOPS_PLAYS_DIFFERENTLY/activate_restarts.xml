<?xml version="1.0" encoding="UTF-8"?>
<!-- ACTIVATE continues a stopped animation here, as the specification says.
     HOOPS restarts it from its beginning. For an animation with
     Active="0", CONTINUE continues in both. -->
<Animdef>
  <Animation Name="conveyor" Target="SPATH:MODEL/belt" Active="0">
    <Timeline>0 50</Timeline>
    <PosInterpolator Name="run">[0 0 0] [5 0 0]</PosInterpolator>
  </Animation>
  <Sensor Name="start">
    <Condition Target="SPATH:MODEL/panel/go" Event="ONLCLICK"/>
    <Action Target="ANIM:conveyor" Type="ACTIVATE"/>
  </Sensor>
  <Sensor Name="stop">
    <Condition Target="SPATH:MODEL/panel/halt" Event="ONLCLICK"/>
    <Action Target="ANIM:conveyor" Type="DEACTIVATE"/>
  </Sensor>
</Animdef>
