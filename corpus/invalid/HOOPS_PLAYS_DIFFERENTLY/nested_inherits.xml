<?xml version="1.0" encoding="UTF-8"?>
<!-- A nested animation that inherits its parent's Target and Loop. HOOPS
     inherits nothing: the wobble has no target there, so it animates nothing,
     and it would play once. -->
<Animdef>
  <Animation Name="lift" Target="SPATH:MODEL/platform" Loop="1">
    <Timeline>0 20</Timeline>
    <PosInterpolator Name="up">[0 0 0] [0 2 0]</PosInterpolator>
    <Animation Name="wobble">
      <Timeline>0 10 20</Timeline>
      <AxisRotInterpolator Name="tilt">0 5 0</AxisRotInterpolator>
    </Animation>
  </Animation>
</Animdef>
