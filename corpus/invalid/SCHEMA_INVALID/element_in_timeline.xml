<!-- A Timeline holds ticks, not elements. -->
<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a">
    <Timeline>0 <Tick>10</Tick></Timeline>
    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>
  </Animation>
</Animdef>
