<!-- The Animation element is never closed. -->
<Animdef Name="broken">
  <Animation Name="a" Target="SPATH:MODEL/a">
    <Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>
</Animdef>
