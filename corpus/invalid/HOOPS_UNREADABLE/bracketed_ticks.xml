<?xml version="1.0" encoding="UTF-8"?>
<!-- Timeline entries in brackets with velocity modifiers. HOOPS reads only
     bare ticks: it takes each bracketed one as tick 0. -->
<Animdef>
  <Animation Name="brake" Target="SPATH:MODEL/car">
    <Timeline>0 [ea 10] [d 20]</Timeline>
    <PosInterpolator Name="stop">[0 0 0] [5 0 0] [6 0 0]</PosInterpolator>
  </Animation>
</Animdef>
