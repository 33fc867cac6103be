<!-- Ticks start at 0; use Delay to shift an animation. -->
<Animdef Name="timing" TicksPerSecond="10">
  <Animation Name="slide" Target="SPATH:MODEL/slider">
    <Timeline>-5 0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 0 0] [2 0 0]</PosInterpolator>
  </Animation>
</Animdef>
