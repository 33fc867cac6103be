<!-- 1.2.3 is not a number. -->
<Animdef Name="timing" TicksPerSecond="10">
  <Animation Name="slide" Target="SPATH:MODEL/slider">
    <Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1.2.3 0 0]</PosInterpolator>
  </Animation>
</Animdef>
