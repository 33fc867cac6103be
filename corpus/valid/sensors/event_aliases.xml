<?xml version="1.0" encoding="UTF-8"?>
<!-- Accepted alternative spellings of events, each reported as a note:
     ONCLICK is read as ONLCLICK, and ONANINIMRUNNING (the misspelling HOOPS
     writes) as ONANIMRUNNING. -->
<Animdef TicksPerSecond="10">
  <Animation Name="pump" Target="SPATH:MODEL/well/pump" Loop="1">
    <Timeline>0 10 20</Timeline>
    <PosInterpolator Name="stroke">[0 0 0] [0 0.3 0] [0 0 0]</PosInterpolator>
  </Animation>
  <Sensor Name="pump_stop">
    <Condition Target="SPATH:MODEL/well/handle" Event="ONCLICK"/>
    <Condition Target="ANIM:pump" Event="ONANINIMRUNNING"/>
    <Action Target="ANIM:pump" Type="DEACTIVATE"/>
  </Sensor>
</Animdef>
