<?xml version="1.0" encoding="UTF-8"?>
<!-- The second light starts 20 ticks late and ends at tick 40. HOOPS stops
     playing at tick 20, the end of the longest Timeline, without counting
     delays, so there the second light never finishes. -->
<Animdef>
  <Animation Name="first" Target="SPATH:MODEL/lights/a">
    <Timeline>0 20</Timeline>
    <ColorInterpolator Name="on">[0 0 0] [1 1 1]</ColorInterpolator>
  </Animation>
  <Animation Name="second" Target="SPATH:MODEL/lights/b" Delay="20">
    <Timeline>0 20</Timeline>
    <ColorInterpolator Name="on">[0 0 0] [1 1 1]</ColorInterpolator>
  </Animation>
</Animdef>
