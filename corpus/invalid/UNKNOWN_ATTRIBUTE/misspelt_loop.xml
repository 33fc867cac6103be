<!-- Names are case-sensitive: LOOP is not Loop. -->
<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a" LOOP="1">
    <Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>
  </Animation>
</Animdef>
