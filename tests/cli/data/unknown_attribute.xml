<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a" Colour="red">
    <Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>
  </Animation>
</Animdef>
