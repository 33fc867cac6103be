<!-- Ticks must be strictly increasing: 5 comes after 10. -->
<Animdef Name="timing" TicksPerSecond="10">
  <Animation Name="slide" Target="SPATH:MODEL/slider">
    <Timeline>0 10 5 20</Timeline>
    <PosInterpolator>[0 0 0] [1 0 0] [2 0 0] [3 0 0]</PosInterpolator>
  </Animation>
</Animdef>
