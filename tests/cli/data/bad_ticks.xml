<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a"><Timeline>
  0 10 5 20
  </Timeline><PosInterpolator>[0 0 0] [1 0 0] [2 0 0] [3 0 0]</PosInterpolator></Animation>
</Animdef>
