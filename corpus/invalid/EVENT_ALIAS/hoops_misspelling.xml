<?xml version="1.0" encoding="UTF-8"?>
<!-- ONANINIMRUNNING is how HOOPS writes ONANIMRUNNING (and then cannot read
     it back). It is accepted, with a note. EVENT_ALIAS (a note, made an
     error by the .args). -->
<Animdef TicksPerSecond="10">
  <Animation Name="drill" Target="SPATH:MODEL/bench/drill" Loop="1">
    <Timeline>0 2</Timeline>
    <AxisRotInterpolator Name="spin">0 360</AxisRotInterpolator>
  </Animation>
  <Sensor Name="guard">
    <Condition Target="SPATH:MODEL/bench/guard" Event="ONLCLICK"/>
    <Condition Target="ANIM:drill" Event="ONANINIMRUNNING"/>
    <Action Target="ANIM:drill" Type="DEACTIVATE"/>
  </Sensor>
</Animdef>
