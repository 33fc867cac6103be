<?xml version="1.0" encoding="UTF-8"?>
<!-- IdleOnly lets an event count only while its target object is in no
     running animation; the target here is an animation, not an object.
     IDLE_ONLY_TARGET (a warning, made an error by -Werror). -->
<Animdef TicksPerSecond="10">
  <Animation Name="pour" Target="SPATH:MODEL/kitchen/kettle">
    <Timeline>0 20</Timeline>
    <AxisRotInterpolator Name="tip" Modifiers="[v 0 0 1]">0 -50</AxisRotInterpolator>
  </Animation>
  <Animation Name="steam" Target="SPATH:MODEL/kitchen/cup/steam" Active="0">
    <Timeline>0 10</Timeline>
    <ScaleInterpolator Name="rise">[1 0.1 1] [1 1 1]</ScaleInterpolator>
  </Animation>
  <Sensor Name="poured">
    <Condition Target="ANIM:pour" Event="ONANIMFINISHED" IdleOnly="1"/>
    <Action Target="ANIM:steam" Type="ACTIVATE"/>
  </Sensor>
</Animdef>
