<?xml version="1.0" encoding="UTF-8"?>
<!-- HOOPS's item tokenizer skips a '+' or '.' before a number (reference 1.4): .5 reads as 5, +1 as 1, -.25 as -0.25; inside a modifier group ([t .5 0 0]) it is not changed, as lint - -hoops (U11) has it -->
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
