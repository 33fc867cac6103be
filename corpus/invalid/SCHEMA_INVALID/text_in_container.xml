<!-- Text belongs in Timeline and interpolators, not in an Animation. -->
<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a">
    0 10
    <Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>
  </Animation>
</Animdef>
