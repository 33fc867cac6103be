<?xml version="1.0" encoding="UTF-8"?>
<!-- A grouping animation: no Timeline of its own, only children. HOOPS
     requires a Timeline on every animation and crashes when it plays one
     without. -->
<Animdef>
  <Animation Name="car">
    <Animation Name="left" Target="SPATH:MODEL/car/left_wheel">
      <Timeline>0 10</Timeline>
      <AxisRotInterpolator Name="roll" Modifiers="[v 1 0 0]">0 360</AxisRotInterpolator>
    </Animation>
    <Animation Name="right" Target="SPATH:MODEL/car/right_wheel">
      <Timeline>0 10</Timeline>
      <AxisRotInterpolator Name="roll" Modifiers="[v 1 0 0]">0 360</AxisRotInterpolator>
    </Animation>
  </Animation>
</Animdef>
