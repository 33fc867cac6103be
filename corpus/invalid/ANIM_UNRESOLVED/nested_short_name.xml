<?xml version="1.0" encoding="UTF-8"?>
<!-- "lamp" is nested inside "lights", so its name is lights/lamp; the
     condition uses the short name, which names no animation.
     ANIM_UNRESOLVED, suggesting lights/lamp. -->
<Animdef TicksPerSecond="10">
  <Animation Name="lights" Target="SPATH:MODEL/room">
    <Animation Name="lamp" Target="SPATH:MODEL/room/lamp">
      <Timeline>0 10</Timeline>
      <ColorInterpolator Name="warm_up">[0.1 0.1 0.1] [1 0.9 0.7]</ColorInterpolator>
    </Animation>
  </Animation>
  <Animation Name="curtain" Target="SPATH:MODEL/room/curtain" Active="0">
    <Timeline>0 30</Timeline>
    <ScaleInterpolator Name="close">[0.2 1 1] [1 1 1]</ScaleInterpolator>
  </Animation>
  <Sensor Name="evening">
    <Condition Target="ANIM:lamp" Event="ONANIMFINISHED"/>
    <Action Target="ANIM:curtain" Type="ACTIVATE"/>
  </Sensor>
</Animdef>
