<?xml version="1.0" encoding="UTF-8"?>
<!-- Default modifiers on the interpolator: every key is a spline here. HOOPS
     reads modifiers from each key only, so there the path is linear. -->
<Animdef>
  <Animation Name="hover" Target="SPATH:MODEL/drone">
    <Timeline>0 10 20</Timeline>
    <PosInterpolator Name="path" Modifiers="b">[0 0 0] [1 1 0] [2 0 0]</PosInterpolator>
  </Animation>
</Animdef>
