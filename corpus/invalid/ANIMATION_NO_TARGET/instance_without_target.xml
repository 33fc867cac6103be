<?xml version="1.0" encoding="UTF-8"?>
<!-- An instance reuses its source's interpolators on its own Target, but
     "swing2" names none (the source's Target does not carry over).
     ANIMATION_NO_TARGET. -->
<Animdef TicksPerSecond="10">
  <Animation Name="swing" Target="SPATH:MODEL/farm/gate1">
    <Timeline>0 10 20</Timeline>
    <AxisRotInterpolator Name="hinge" Modifiers="[v 0 1 0]">0 60 0</AxisRotInterpolator>
  </Animation>
  <Animation Name="swing2" InstanceOf="swing" Delay="5"/>
</Animdef>
