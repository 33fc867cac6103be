<?xml version="1.0" encoding="UTF-8"?>
<!-- The remaining quaternion modifiers: * as the first key starts from the
     target's current rotation, and r (relative) is accepted as HOOPS
     writes it, without effect. -->
<Animdef TicksPerSecond="10">
  <Animation Name="align" Target="SPATH:MODEL/satellite/dish">
    <Timeline>0 15 30</Timeline>
    <QuatRotInterpolator Name="point">* [r 0 0.258819 0 0.965926] [r l 0 0.5 0 0.866025]</QuatRotInterpolator>
  </Animation>
</Animdef>
