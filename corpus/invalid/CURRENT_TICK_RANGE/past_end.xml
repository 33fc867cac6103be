<?xml version="1.0" encoding="UTF-8"?>
<!-- CurrentTick="90" on an animation that ends at tick 60 and does not
     loop: it would start finished. CURRENT_TICK_RANGE, a warning, made an
     error by the .args. -->
<Animdef TicksPerSecond="1">
  <Animation Name="seconds" Target="SPATH:MODEL/clock/second_hand" CurrentTick="90">
    <Timeline>0 60</Timeline>
    <AxisRotInterpolator Name="sweep">0 -360</AxisRotInterpolator>
  </Animation>
</Animdef>
