<?xml version="1.0" encoding="UTF-8"?>
<!-- Attributes on the line after the tag name. HOOPS ends a tag name only at
     a space, so there the line break becomes part of the name and the
     animation is an unknown element it skips. -->
<Animdef>
  <Animation
      Name="spin" Target="SPATH:MODEL/top">
    <Timeline>0 10</Timeline>
    <AxisRotInterpolator Name="turn">0 360</AxisRotInterpolator>
  </Animation>
</Animdef>
