<?xml version="1.0" encoding="UTF-8"?>
<!-- A TargetObject narrowed to two faces of its shell by a SubTarget. HOOPS
     skips SubTarget elements, so there the colour change applies to the
     whole lid. -->
<Animdef>
  <TargetObject Name="lid" Path="SPATH:MODEL/box/lid">
    <SubTarget Name="top" Type="FACES" Indices="0 1"/>
  </TargetObject>
  <Animation Name="blush" Target="TOB:lid">
    <Timeline>0 10</Timeline>
    <ColorInterpolator Name="tint">[1 1 1] [1 0 0]</ColorInterpolator>
  </Animation>
</Animdef>
