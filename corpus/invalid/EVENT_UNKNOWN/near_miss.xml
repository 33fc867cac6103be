<?xml version="1.0" encoding="UTF-8"?>
<!-- The event is misspelt ONANIMFINSHED. EVENT_UNKNOWN, suggesting
     ONANIMFINISHED. -->
<Animdef TicksPerSecond="10">
  <Animation Name="fill" Target="SPATH:MODEL/tank/level">
    <Timeline>0 50</Timeline>
    <ScaleInterpolator Name="rise">[1 0.1 1] [1 1 1]</ScaleInterpolator>
  </Animation>
  <Animation Name="overflow" Target="SPATH:MODEL/tank/warning" Active="0">
    <Timeline>0 5</Timeline>
    <ColorInterpolator Name="red">[0.2 0 0] [1 0 0]</ColorInterpolator>
  </Animation>
  <Sensor Name="full">
    <Condition Target="ANIM:fill" Event="ONANIMFINSHED"/>
    <Action Target="ANIM:overflow" Type="ACTIVATE"/>
  </Sensor>
</Animdef>
