<?xml version="1.0" encoding="UTF-8"?>
<!-- A TargetObject with every attribute: Name, Path, Pivot (bracketed, as
     HOOPS writes it), Collision, and the initial Rotation (a unit quaternion,
     45 degrees about z) and Scale of its modelling matrix. The animation
     refers to it as TOB:lid. -->
<Animdef TicksPerSecond="10">
  <TargetObject Name="lid"
                Path="SPATH:MODEL/box/lid"
                Pivot="[0 -1 0]"
                Collision="1"
                Rotation="0 0 0.382683 0.923880"
                Scale="1 1 2"/>
  <Animation Name="open" Target="TOB:lid">
    <Timeline>0 20</Timeline>
    <AxisRotInterpolator Name="hinge" Modifiers="[v 1 0 0]">0 -110</AxisRotInterpolator>
  </Animation>
</Animdef>
