<?xml version="1.0" encoding="UTF-8"?>
<!-- Loop: 0 plays once (also the default), 1 repeats without end, 3 plays
     three times. -->
<Animdef TicksPerSecond="10">
  <Animation Name="once" Target="SPATH:MODEL/signs/a" Loop="0">
    <Timeline>0 10</Timeline>
    <AxisRotInterpolator Name="turn">0 90</AxisRotInterpolator>
  </Animation>
  <Animation Name="forever" Target="SPATH:MODEL/signs/b" Loop="1">
    <Timeline>0 10</Timeline>
    <AxisRotInterpolator Name="turn">0 90</AxisRotInterpolator>
  </Animation>
  <Animation Name="three_times" Target="SPATH:MODEL/signs/c" Loop="3">
    <Timeline>0 10</Timeline>
    <AxisRotInterpolator Name="turn">0 90</AxisRotInterpolator>
  </Animation>
</Animdef>
