<?xml version="1.0" encoding="UTF-8"?>
<!-- Two animations called "open": one inside the TargetObject, one at the
     top level. Animations inside TargetObjects share the top-level names,
     so ANIM:open would be ambiguous. NAME_DUPLICATE at the second. -->
<Animdef TicksPerSecond="10">
  <TargetObject Name="lid" Path="SPATH:MODEL/chest/lid" Pivot="0 0 -0.3">
    <Animation Name="open">
      <Timeline>0 15</Timeline>
      <AxisRotInterpolator Name="hinge" Modifiers="[v 1 0 0]">0 -100</AxisRotInterpolator>
    </Animation>
  </TargetObject>
  <Animation Name="open" Target="SPATH:MODEL/chest/drawer">
    <Timeline>0 10</Timeline>
    <PosInterpolator Name="slide">[0 0 0] [0 0 0.25]</PosInterpolator>
  </Animation>
</Animdef>
