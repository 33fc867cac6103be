<?xml version="1.0" encoding="UTF-8"?>
<!-- Inside "wipers", two children are both called "blade": the second
     should have been "blade_right". NAME_DUPLICATE for wipers/blade. -->
<Animdef TicksPerSecond="10">
  <Animation Name="wipers" Target="SPATH:MODEL/car" Loop="1" RLoop="1">
    <Animation Name="blade" Target="SPATH:MODEL/car/wiper_left">
      <Timeline>0 8</Timeline>
      <AxisRotInterpolator Name="sweep">0 95</AxisRotInterpolator>
    </Animation>
    <Animation Name="blade" Target="SPATH:MODEL/car/wiper_right">
      <Timeline>0 8</Timeline>
      <AxisRotInterpolator Name="sweep">0 95</AxisRotInterpolator>
    </Animation>
  </Animation>
</Animdef>
