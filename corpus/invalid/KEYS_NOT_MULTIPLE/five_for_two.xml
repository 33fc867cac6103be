<!-- 5 keys for 2 ticks: more keys than ticks and not a multiple. -->
<Animdef Name="timing" TicksPerSecond="10">
  <Animation Name="slide" Target="SPATH:MODEL/slider">
    <Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 0 0] [2 0 0] [3 0 0] [4 0 0]</PosInterpolator>
  </Animation>
</Animdef>
