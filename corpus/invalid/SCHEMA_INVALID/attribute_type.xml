<!-- Loop is an integer and Active a 0/1 flag. -->
<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a" Loop="forever" Active="true">
    <Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>
  </Animation>
</Animdef>
