<?xml version="1.0" encoding="UTF-8"?>
<!-- Linear position keys: [x y z] without a modifier is linear, and l says
     so explicitly. Values are translations of the target segment. -->
<Animdef TicksPerSecond="10">
  <Animation Name="lift" Target="SPATH:MODEL/elevator/cabin">
    <Timeline>0 30 40 70</Timeline>
    <PosInterpolator Name="shaft">[0 0 0] [l 0 3 0] [0 3 0] [l 0 6 0]</PosInterpolator>
  </Animation>
</Animdef>
