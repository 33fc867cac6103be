<!-- NaN and infinities are refused. -->
<Animdef Name="timing" TicksPerSecond="10">
  <Animation Name="slide" Target="SPATH:MODEL/slider">
    <Timeline>0 10</Timeline>
    <PosInterpolator>[0 NaN 0] [1 0 inf]</PosInterpolator>
  </Animation>
</Animdef>
