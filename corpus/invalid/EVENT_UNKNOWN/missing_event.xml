<?xml version="1.0" encoding="UTF-8"?>
<!-- The condition names its target but no Event, so it can never hold.
     EVENT_UNKNOWN (with an empty event). -->
<Animdef TicksPerSecond="10">
  <Animation Name="ring" Target="SPATH:MODEL/phone/bell" Active="0">
    <Timeline>0 1 2 3</Timeline>
    <AxisRotInterpolator Name="shake">0 10 -10 0</AxisRotInterpolator>
  </Animation>
  <Sensor Name="call">
    <Condition Target="SPATH:MODEL/phone/button"/>
    <Action Target="ANIM:ring" Type="ACTIVATE"/>
  </Sensor>
</Animdef>
