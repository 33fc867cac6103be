<?xml version="1.0" encoding="UTF-8"?>
<!-- A looping animation whose Timeline starts at tick 10. Here each cycle runs
     from tick 10 to 30; HOOPS repeats from tick 0, so every cycle there starts
     with 10 ticks in which nothing moves. -->
<Animdef>
  <Animation Name="pulse" Target="SPATH:MODEL/beacon" Loop="1">
    <Timeline>10 20 30</Timeline>
    <ScaleInterpolator Name="throb">[1 1 1] [1.2 1.2 1.2] [1 1 1]</ScaleInterpolator>
  </Animation>
</Animdef>
