<!-- PosInterpolatr is not an element of the format: did you mean PosInterpolator?. -->
<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a">
    <Timeline>0 10</Timeline>
    <PosInterpolatr>[0 0 0] [1 0 0]</PosInterpolatr>
  </Animation>
</Animdef>
