<?xml version="1.0" encoding="UTF-8"?>
<!-- TicksPerSecond="0": a tick would last forever. TICKS_PER_SECOND. -->
<Animdef TicksPerSecond="0">
  <Animation Name="slide" Target="SPATH:MODEL/drawer">
    <Timeline>0 10</Timeline>
    <PosInterpolator Name="out">[0 0 0] [0 0 0.4]</PosInterpolator>
  </Animation>
</Animdef>
