<?xml version="1.0" encoding="UTF-8"?>
<!-- The lid turns about its hinge at Pivot 0 1 0, the centre of rotation as
     the schema says. HOOPS rotates about the negated point, 0 -1 0, so there
     the lid swings about the wrong edge. -->
<Animdef>
  <TargetObject Name="lid" Path="SPATH:MODEL/box/lid" Pivot="0 1 0"/>
  <Animation Name="open" Target="TOB:lid">
    <Timeline>0 10</Timeline>
    <AxisRotInterpolator Name="hinge" Modifiers="[v 1 0 0]">0 -100</AxisRotInterpolator>
  </Animation>
</Animdef>
