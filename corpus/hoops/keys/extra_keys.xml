<?xml version="1.0" encoding="UTF-8"?>
<!-- More keys than timeline entries (reference 5): HOOPS plays key i at tick i and never reaches the rest; the format would read 6 keys on 3 ticks as 2 keys a tick, and refuses 4 on 3. Both keep their first 3. -->
<Animdef Name="extra" TicksPerSecond="10">
  <Animation Target="SPATH:MODEL/a" Name="double" Loop="0" Delay="0">
    <Timeline>0 10 20</Timeline>
    <PosInterpolator Name="0">[0.000000 0.000000 0.000000] [1.000000 0.000000 0.000000] [2.000000 0.000000 0.000000]</PosInterpolator>
    <AxisRotInterpolator Name="1">0.000000 90.000000 180.000000</AxisRotInterpolator>
  </Animation>
</Animdef>
