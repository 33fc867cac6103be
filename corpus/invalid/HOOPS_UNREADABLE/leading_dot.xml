<?xml version="1.0" encoding="UTF-8"?>
<!-- Numbers written without a leading zero. HOOPS's number reader skips a
     leading dot: it reads .5 as 5 and .25 as 25. -->
<Animdef>
  <Animation Name="nudge" Target="SPATH:MODEL/cup">
    <Timeline>0 10</Timeline>
    <PosInterpolator Name="slide">[0 0 0] [.5 0 .25]</PosInterpolator>
  </Animation>
</Animdef>
