<?xml version="1.0" encoding="UTF-8"?>
<Animdef Name="squad" TicksPerSecond="10" Delay="0">
  <Animation Target="SPATH:MODEL/turntable" Name="0" Loop="0" Delay="0">
    <Timeline>0 10 20</Timeline>
    <QuatRotInterpolator Name="0">[b 0.000000 0.000000 0.000000 1.000000] [b 0.707107 0.000000 0.000000 0.707107] [ 0.707107 0.000000 0.707107 0.000000]</QuatRotInterpolator>
  </Animation>
</Animdef>
