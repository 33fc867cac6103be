<?xml version="1.0" encoding="UTF-8"?>
<!-- Loop="2500000000", meant as "very many times": the count is stored in
     32 bits, but players refuse 2^31 or more (as for times), so Loop must
     be below 2^31; Loop="1" repeats forever. NUMBER_INVALID. -->
<Animdef TicksPerSecond="10">
  <Animation Name="blink" Target="SPATH:MODEL/beacon/lamp" Loop="2500000000">
    <Timeline>0 5 10</Timeline>
    <ColorInterpolator Name="glow">[1 0 0] [1 1 0] [1 0 0]</ColorInterpolator>
  </Animation>
</Animdef>
