<?xml version="1.0" encoding="UTF-8"?>
<!-- A second wheel reuses the first wheel's animation through InstanceOf.
     HOOPS skips an Animation with InstanceOf, children included, so the rear
     wheel stands still there. -->
<Animdef>
  <Animation Name="front" Target="SPATH:MODEL/car/front_wheel" Loop="1">
    <Timeline>0 10</Timeline>
    <AxisRotInterpolator Name="roll" Modifiers="[v 1 0 0]">0 360</AxisRotInterpolator>
  </Animation>
  <Animation Name="rear" Target="SPATH:MODEL/car/rear_wheel" InstanceOf="front"/>
</Animdef>
