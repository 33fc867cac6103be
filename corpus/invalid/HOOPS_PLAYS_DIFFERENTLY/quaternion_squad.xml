<?xml version="1.0" encoding="UTF-8"?>
<!-- Quaternion keys without a modifier: SLERP here (the specification),
     squad in HOOPS, whose default it is. The second interpolator writes l and
     b on its keys and plays alike in both. -->
<Animdef>
  <Animation Name="turn" Target="SPATH:MODEL/head">
    <Timeline>0 10 20</Timeline>
    <QuatRotInterpolator Name="nod">[0 0 0 1] [0.3826834 0 0 0.9238795] [0 0 0 1]</QuatRotInterpolator>
  </Animation>
  <Animation Name="look" Target="SPATH:MODEL/eyes">
    <Timeline>0 10 20</Timeline>
    <QuatRotInterpolator Name="roll">[l 0 0 0 1] [b 0 0.3826834 0 0.9238795] [0 0 0 1]</QuatRotInterpolator>
  </Animation>
</Animdef>
