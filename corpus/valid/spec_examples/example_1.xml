<?xml version="1.0" encoding="UTF-8"?>
<!-- The specification's first timeline example. With TicksPerSecond 10 the
     timeline values 0, 0.2, 0.8 and 1.2 s are ticks 0 2 8 12. Three rotation
     values (0, 90, 180 degrees) for four ticks: the last tick is unused, so
     the rotation goes from 0 to 180 degrees in 0.8 s and then stops or
     restarts, according to the loop setting. -->
<Animdef TicksPerSecond="10">
  <Animation Name="example1" Target="SPATH:MODEL/object">
    <Timeline>0 2 8 12</Timeline>
    <AxisRotInterpolator Name="rotation">0 90 180</AxisRotInterpolator>
  </Animation>
</Animdef>
