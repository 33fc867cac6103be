<?xml version="1.0" encoding="UTF-8"?>
<!-- An animation targets the path SPATH:MODEL/cart before a TargetObject
     names it. HOOPS makes an unnamed object for the path at the first
     animation and keeps it, so there TOB:cart does not resolve. -->
<Animdef>
  <Animation Name="push" Target="SPATH:MODEL/cart">
    <Timeline>0 10</Timeline>
    <PosInterpolator Name="ahead">[0 0 0] [1 0 0]</PosInterpolator>
  </Animation>
  <TargetObject Name="cart" Path="SPATH:MODEL/cart"/>
  <Animation Name="steer" Target="TOB:cart">
    <Timeline>0 10</Timeline>
    <AxisRotInterpolator Name="turn">0 30</AxisRotInterpolator>
  </Animation>
</Animdef>
