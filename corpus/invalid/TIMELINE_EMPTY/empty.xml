<!-- A Timeline needs at least one tick. -->
<Animdef Name="timing" TicksPerSecond="10">
  <Animation Name="slide" Target="SPATH:MODEL/slider">
    <Timeline></Timeline>
    <PosInterpolator>[0 0 0]</PosInterpolator>
  </Animation>
</Animdef>
