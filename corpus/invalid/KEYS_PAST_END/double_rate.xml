<!-- Six keys for three ticks: keys 4 and 5 lie past tick 20 (a note; an error by the .args). -->
<Animdef Name="timing" TicksPerSecond="10">
  <Animation Name="slide" Target="SPATH:MODEL/slider">
    <Timeline>0 10 20</Timeline>
    <PosInterpolator>[0 0 0] [1 0 0] [2 0 0] [3 0 0] [4 0 0] [5 0 0]</PosInterpolator>
  </Animation>
</Animdef>
