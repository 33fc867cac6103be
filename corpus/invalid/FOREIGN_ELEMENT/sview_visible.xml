<!-- VisibleInterpolator comes from SView's dialect; hsfanim skips it. -->
<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a">
    <Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>
    <VisibleInterpolator>1 0</VisibleInterpolator>
  </Animation>
</Animdef>
