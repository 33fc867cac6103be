<!-- An interpolator needs at least one key. -->
<Animdef Name="timing" TicksPerSecond="10">
  <Animation Name="slide" Target="SPATH:MODEL/slider">
    <Timeline>0 10</Timeline>
    <PosInterpolator></PosInterpolator>
  </Animation>
</Animdef>
