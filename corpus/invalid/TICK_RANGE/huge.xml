<!-- Ticks stay below 2^31. -->
<Animdef Name="timing" TicksPerSecond="10">
  <Animation Name="slide" Target="SPATH:MODEL/slider">
    <Timeline>0 10 4294967296</Timeline>
    <PosInterpolator>[0 0 0] [1 0 0] [2 0 0]</PosInterpolator>
  </Animation>
</Animdef>
