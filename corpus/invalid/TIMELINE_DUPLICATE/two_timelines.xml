<!-- One Timeline per Animation; HOOPS would silently keep the last. -->
<Animdef>
  <Animation Name="slide" Target="SPATH:MODEL/slider">
    <Timeline>0 10</Timeline>
    <Timeline>0 20</Timeline>
    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>
  </Animation>
</Animdef>
