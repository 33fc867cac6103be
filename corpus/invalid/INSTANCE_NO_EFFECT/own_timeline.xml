<?xml version="1.0" encoding="UTF-8"?>
<!-- An instance uses its source's Timeline and interpolators; the ones
     "swing2" defines itself are ignored. INSTANCE_NO_EFFECT (a note, made
     an error by the .args) at each. -->
<Animdef TicksPerSecond="10">
  <Animation Name="swing" Target="SPATH:MODEL/farm/gate1">
    <Timeline>0 10 20</Timeline>
    <AxisRotInterpolator Name="hinge" Modifiers="[v 0 1 0]">0 60 0</AxisRotInterpolator>
  </Animation>
  <Animation Name="swing2" Target="SPATH:MODEL/farm/gate2" InstanceOf="swing">
    <Timeline>0 20 40</Timeline>
    <AxisRotInterpolator Name="hinge" Modifiers="[v 0 1 0]">0 -60 0</AxisRotInterpolator>
  </Animation>
</Animdef>
