<?xml version="1.0" encoding="UTF-8"?>
<!-- A looping animation wraps CurrentTick into its Timeline, but
     CurrentTick is still a time in ticks: 2147483648 is 2^31, one past the
     largest. TICK_RANGE. -->
<Animdef TicksPerSecond="10">
  <Animation Name="spin" Target="SPATH:MODEL/fan/blades" Loop="1" CurrentTick="2147483648">
    <Timeline>0 10</Timeline>
    <AxisRotInterpolator Name="turn">0 360</AxisRotInterpolator>
  </Animation>
</Animdef>
