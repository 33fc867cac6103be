<?xml version="1.0" encoding="UTF-8"?>
<!-- Whole modelling matrices, 16 numbers per key in HOOPS order (row
     vectors: elements 3, 7, 11 are 0, 15 is 1, 12 to 14 the translation).
     Keys hold until the next: identity, a quarter turn about z moved by 2
     along x, then scaled by 2 and lifted. -->
<Animdef TicksPerSecond="10">
  <Animation Name="poses" Target="SPATH:MODEL/robot/base">
    <Timeline>0 10 20</Timeline>
    <MatrixInterpolator Name="snap">
      [1 0 0 0  0 1 0 0  0 0 1 0  0 0 0 1]
      [0 1 0 0  -1 0 0 0  0 0 1 0  2 0 0 1]
      [2 0 0 0  0 2 0 0  0 0 2 0  0 1.5 0 1]
    </MatrixInterpolator>
  </Animation>
</Animdef>
