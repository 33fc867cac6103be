<?xml version="1.0" encoding="UTF-8"?>
<!-- A root without attributes: TicksPerSecond defaults to 10 and Delay to 0,
     so this one-second slide starts at once. -->
<Animdef>
  <Animation Name="slide" Target="SPATH:MODEL/drawer">
    <Timeline>0 10</Timeline>
    <PosInterpolator Name="out">[0 0 0] [0 0 0.4]</PosInterpolator>
  </Animation>
</Animdef>
