<!-- 1e400 is beyond the range of a float. -->
<Animdef Name="timing" TicksPerSecond="10">
  <Animation Name="slide" Target="SPATH:MODEL/slider">
    <Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1e400 0 0]</PosInterpolator>
  </Animation>
</Animdef>
