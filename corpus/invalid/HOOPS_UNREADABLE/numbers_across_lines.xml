<?xml version="1.0" encoding="UTF-8"?>
<!-- A matrix key written over four lines. Inside brackets HOOPS separates
     numbers only at spaces: it reads the last number of one line and the
     first of the next as one number. -->
<Animdef>
  <Animation Name="place" Target="SPATH:MODEL/crate">
    <Timeline>0 10</Timeline>
    <MatrixInterpolator Name="spots">[1 0 0 0
      0 1 0 0
      0 0 1 0
      0 0 0 1] [1 0 0 0 0 1 0 0 0 0 1 0 2 0 0 1]</MatrixInterpolator>
  </Animation>
</Animdef>
