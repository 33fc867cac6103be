<?xml version="1.0" encoding="UTF-8"?>
<!-- Ease in and out: the segment that starts at an ea key starts and ends
     gently. Written bare (ea), bracketed ([ea], as HOOPS writes it), and
     combined with a spline ([[ea] b ...]). -->
<Animdef TicksPerSecond="10">
  <Animation Name="tray" Target="SPATH:MODEL/printer/tray">
    <Timeline>0 20 40 60</Timeline>
    <PosInterpolator Name="feed">[ea 0 0 0] [[ea] 0 0 0.3] [[ea] b 0 0.1 0.5] [0 0 0.6]</PosInterpolator>
  </Animation>
</Animdef>
