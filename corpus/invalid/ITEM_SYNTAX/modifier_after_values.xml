<!-- Modifiers come before the values. -->
<Animdef Name="timing" TicksPerSecond="10">
  <Animation Name="slide" Target="SPATH:MODEL/slider">
    <Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 0 0 b]</PosInterpolator>
  </Animation>
</Animdef>
