<!-- l (linear) and b (spline) contradict each other. -->
<Animdef Name="timing" TicksPerSecond="10">
  <Animation Name="slide" Target="SPATH:MODEL/slider">
    <Timeline>0 10</Timeline>
    <PosInterpolator>[l b 0 0 0] [1 0 0]</PosInterpolator>
  </Animation>
</Animdef>
