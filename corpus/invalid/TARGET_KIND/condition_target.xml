<?xml version="1.0" encoding="UTF-8"?>
<!-- ONANIMFINISHED waits for an animation (ANIM:), but the condition names
     the segment the animation moves. TARGET_KIND. -->
<Animdef TicksPerSecond="10">
  <Animation Name="lower" Target="SPATH:MODEL/lift/cage">
    <Timeline>0 50</Timeline>
    <PosInterpolator Name="down">[0 10 0] [0 0 0]</PosInterpolator>
  </Animation>
  <Animation Name="doors" Target="SPATH:MODEL/lift/doors" Active="0">
    <Timeline>0 10</Timeline>
    <ScaleInterpolator Name="open">[1 1 1] [0.1 1 1]</ScaleInterpolator>
  </Animation>
  <Sensor Name="arrived">
    <Condition Target="SPATH:MODEL/lift/cage" Event="ONANIMFINISHED"/>
    <Action Target="ANIM:doors" Type="ACTIVATE"/>
  </Sensor>
</Animdef>
