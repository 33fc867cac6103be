<?xml version="1.0" encoding="UTF-8"?>
<!-- "ACTIVTE" is no action type, and it is not marked user-defined with a
     "$", so players quietly ignore it. ACTION_UNKNOWN (a note, made an
     error by the .args), suggesting ACTIVATE. -->
<Animdef TicksPerSecond="10">
  <Animation Name="raise" Target="SPATH:MODEL/bridge/deck" Active="0">
    <Timeline>0 60</Timeline>
    <AxisRotInterpolator Name="bascule" Modifiers="[v 1 0 0]">0 -70</AxisRotInterpolator>
  </Animation>
  <Sensor Name="ship_coming">
    <Condition Target="SPATH:MODEL/bridge/control" Event="ONLCLICK"/>
    <Action Target="ANIM:raise" Type="ACTIVTE"/>
  </Sensor>
</Animdef>
