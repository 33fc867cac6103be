<?xml version="1.0" encoding="UTF-8"?>
<Animdef Name="signs" TicksPerSecond="10">
  <Animation Target="SPATH:MODEL/a" Name="pos" Loop="0" Delay="0">
    <Timeline>0 10 20</Timeline>
    <PosInterpolator Name="0">[0.000000 0.000000 0.000000] [1 5 -.25] [[t .5 0 0] 2.000000 0.000000 0.000000]</PosInterpolator>
  </Animation>
  <Animation Target="SPATH:MODEL/b" Name="switch" Loop="0" Delay="0">
    <Timeline>0 10</Timeline>
    <SegSwitchInterpolator Name="0">"SPATH:MODEL/b/.5" "SPATH:MODEL/b/+1"</SegSwitchInterpolator>
  </Animation>
</Animdef>
