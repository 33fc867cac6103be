<?xml version="1.0" encoding="UTF-8"?>
<!-- A TargetObject that sets the initial rotation and scale of its segment.
     HOOPS reads neither attribute and keeps the rotation and scale the
     segment has in the model. -->
<Animdef>
  <TargetObject Name="arrow" Path="SPATH:MODEL/arrow"
      Rotation="0 0 0.7071068 0.7071068" Scale="2 2 2"/>
  <Animation Name="slide" Target="TOB:arrow">
    <Timeline>0 10</Timeline>
    <PosInterpolator Name="along">[0 0 0] [1 0 0]</PosInterpolator>
  </Animation>
</Animdef>
