<?xml version="1.0" encoding="UTF-8"?>
<!-- Loop="3" plays the bounce three times here. HOOPS reads Loop as a flag
     and repeats forever for any value above 0. -->
<Animdef>
  <Animation Name="bounce" Target="SPATH:MODEL/ball" Loop="3">
    <Timeline>0 5 10</Timeline>
    <PosInterpolator Name="hop">[0 0 0] [0 1 0] [0 0 0]</PosInterpolator>
  </Animation>
</Animdef>
