<?xml version="1.0" encoding="UTF-8"?>
<Animdef Name="late" TicksPerSecond="10" Delay="0">
  <Animation Target="SPATH:MODEL/piston" Name="pump" Loop="1" Delay="0">
    <Timeline>10 20</Timeline>
    <PosInterpolator Name="0">[0.000000 0.000000 0.000000] [10.000000 0.000000 0.000000]</PosInterpolator>
  </Animation>
</Animdef>
