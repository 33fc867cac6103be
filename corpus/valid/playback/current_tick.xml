<?xml version="1.0" encoding="UTF-8"?>
<!-- CurrentTick: playback of the clock hand starts at tick 15 of its
     timeline, a quarter of the way round, instead of at tick 0. -->
<Animdef TicksPerSecond="1">
  <Animation Name="seconds" Target="SPATH:MODEL/clock/second_hand" Loop="1" CurrentTick="15">
    <Timeline>0 60</Timeline>
    <AxisRotInterpolator Name="sweep">0 -360</AxisRotInterpolator>
  </Animation>
</Animdef>
