<?xml version="1.0" encoding="UTF-8"?>
<!-- An animation refers to TOB:wheel before the TargetObject is defined.
     HOOPS resolves TOB: references as it reads them and binds this one to a
     dead object, so there the wheel does not turn. -->
<Animdef>
  <Animation Name="roll" Target="TOB:wheel">
    <Timeline>0 10</Timeline>
    <AxisRotInterpolator Name="turn" Modifiers="[v 1 0 0]">0 360</AxisRotInterpolator>
  </Animation>
  <TargetObject Name="wheel" Path="SPATH:MODEL/cart/wheel"/>
</Animdef>
