<?xml version="1.0" encoding="UTF-8"?>
<!-- An unsorted Timeline with a duplicate (hoops-mvo-reference.md 5): HOOPS inserts 0, 20, 10
     and 20 in sorted place, the second 20 replacing the first, so its ticks are 0 10 20; the keys
     stay in document order, so x = 0 at tick 0, 5 at tick 10, 1 at tick 20, and the fourth key
     (9) is never reached. By hand: tick 5: x 2.5; tick 10: 5; tick 15: 3; tick 20 and after: 1. -->
<Animdef Name="order" TicksPerSecond="10" Delay="0">
  <Animation Target="SPATH:MODEL/slider" Name="0" Loop="0" Delay="0">
    <Timeline>0 10 20</Timeline>
    <PosInterpolator Name="0">[0.000000 0.000000 0.000000] [5.000000 0.000000 0.000000] [1.000000 0.000000 0.000000]</PosInterpolator>
  </Animation>
</Animdef>
