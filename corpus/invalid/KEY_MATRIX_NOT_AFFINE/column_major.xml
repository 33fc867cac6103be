<?xml version="1.0" encoding="UTF-8"?>
<!-- The second matrix is written in column-major order (OpenGL style): its
     translation is in elements 3, 7 and 11 instead of 12, 13 and 14. HOOPS
     matrices are row-vector matrices whose last column is 0 0 0 1.
     KEY_MATRIX_NOT_AFFINE, a warning, made an error by the .args. -->
<Animdef TicksPerSecond="10">
  <Animation Name="poses" Target="SPATH:MODEL/robot/base">
    <Timeline>0 10</Timeline>
    <MatrixInterpolator Name="snap">
      [1 0 0 0  0 1 0 0  0 0 1 0  0 0 0 1]
      [1 0 0 2  0 1 0 0  0 0 1 0.5  0 0 0 1]
    </MatrixInterpolator>
  </Animation>
</Animdef>
