<?xml version="1.0" encoding="UTF-8"?>
<!-- The actions on animations: ACTIVATE (continue from the current position;
     Value 5 adds a delay of 5 ticks), DEACTIVATE (stop there), CONTINUE (the
     same as ACTIVATE, as HOOPS names it), RESET (stop and rewind) and
     RESTART (start over), each on its own button. -->
<Animdef TicksPerSecond="10">
  <Animation Name="belt" Target="SPATH:MODEL/factory/belt" Active="0" Loop="1">
    <Timeline>0 20</Timeline>
    <PosInterpolator Name="run">[0 0 0] [1 0 0]</PosInterpolator>
  </Animation>
  <Sensor Name="play">
    <Condition Target="SPATH:MODEL/factory/buttons/play" Event="ONLCLICK"/>
    <Action Target="ANIM:belt" Type="ACTIVATE" Value="5"/>
  </Sensor>
  <Sensor Name="pause">
    <Condition Target="SPATH:MODEL/factory/buttons/pause" Event="ONLCLICK"/>
    <Action Target="ANIM:belt" Type="DEACTIVATE"/>
  </Sensor>
  <Sensor Name="resume">
    <Condition Target="SPATH:MODEL/factory/buttons/resume" Event="ONLCLICK"/>
    <Action Target="ANIM:belt" Type="CONTINUE"/>
  </Sensor>
  <Sensor Name="stop">
    <Condition Target="SPATH:MODEL/factory/buttons/stop" Event="ONLCLICK"/>
    <Action Target="ANIM:belt" Type="RESET"/>
  </Sensor>
  <Sensor Name="again">
    <Condition Target="SPATH:MODEL/factory/buttons/again" Event="ONLCLICK"/>
    <Action Target="ANIM:belt" Type="RESTART"/>
  </Sensor>
</Animdef>
