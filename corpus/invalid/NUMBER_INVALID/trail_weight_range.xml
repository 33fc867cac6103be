<?xml version="1.0" encoding="UTF-8"?>
<!-- A trail's Weight is a line weight stored in 32 bits (signed);
     4294967295 does not fit. NUMBER_INVALID. -->
<Animdef TicksPerSecond="10">
  <Animation Name="comet" Target="SPATH:MODEL/sky/comet">
    <Timeline>0 20 40</Timeline>
    <TrailInterpolator Name="tail" Weight="4294967295">[0 0 0] [5 2 0] [10 0 0]</TrailInterpolator>
  </Animation>
</Animdef>
