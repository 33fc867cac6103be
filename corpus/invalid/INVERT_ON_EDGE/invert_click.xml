<?xml version="1.0" encoding="UTF-8"?>
<!-- Invert negates states (ONANIMRUNNING, ONSENSORACTIVE); a click happens
     at an instant and cannot be negated. INVERT_ON_EDGE (a warning, made an
     error by -Werror). -->
<Animdef TicksPerSecond="10">
  <Animation Name="fold" Target="SPATH:MODEL/chair/seat" Active="0">
    <Timeline>0 10</Timeline>
    <AxisRotInterpolator Name="tilt" Modifiers="[v 1 0 0]">0 85</AxisRotInterpolator>
  </Animation>
  <Sensor Name="fold_seat">
    <Condition Target="SPATH:MODEL/chair/seat" Event="ONLCLICK" Invert="1"/>
    <Action Target="ANIM:fold" Type="ACTIVATE"/>
  </Sensor>
</Animdef>
