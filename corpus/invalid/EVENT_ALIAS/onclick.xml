<?xml version="1.0" encoding="UTF-8"?>
<!-- ONCLICK is accepted and read as ONLCLICK, with a note asking for the
     canonical name. EVENT_ALIAS (a note, made an error by the .args). -->
<Animdef TicksPerSecond="10">
  <Animation Name="pop" Target="SPATH:MODEL/toaster/bread" Active="0">
    <Timeline>0 3</Timeline>
    <PosInterpolator Name="up">[0 0 0] [0 0.08 0]</PosInterpolator>
  </Animation>
  <Sensor Name="lever">
    <Condition Target="SPATH:MODEL/toaster/lever" Event="ONCLICK"/>
    <Action Target="ANIM:pop" Type="RESTART"/>
  </Sensor>
</Animdef>
