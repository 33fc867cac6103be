<!-- Interpolators need a Timeline to place their keys in time. -->
<Animdef>
  <Animation Name="slide" Target="SPATH:MODEL/slider">
    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>
  </Animation>
</Animdef>
