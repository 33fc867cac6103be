<?xml version="1.0" encoding="UTF-8"?>
<!-- TicksPerSecond="10000000000", ticks of a tenth of a nanosecond: the
     rate is stored in 32 bits. NUMBER_INVALID. -->
<Animdef TicksPerSecond="10000000000">
  <Animation Name="slide" Target="SPATH:MODEL/drawer">
    <Timeline>0 10</Timeline>
    <PosInterpolator Name="out">[0 0 0] [0 0 0.4]</PosInterpolator>
  </Animation>
</Animdef>
