<?xml version="1.0" encoding="UTF-8"?>
<!-- Delay="-5" on an animation, meant to start it early: delays count
     ticks from the start and cannot be negative. TIME_NEGATIVE. -->
<Animdef TicksPerSecond="10">
  <Animation Name="d1" Target="SPATH:MODEL/dominoes/d1" Delay="-5">
    <Timeline>0 6</Timeline>
    <AxisRotInterpolator Name="fall" Modifiers="v 1 0 0">0 80</AxisRotInterpolator>
  </Animation>
</Animdef>
