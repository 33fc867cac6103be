<?xml version="1.0" encoding="UTF-8"?>
<!-- Frame-by-frame animation by visibility: at each key the named segment is
     shown and the other frames are hidden. Keys are quoted segment paths. -->
<Animdef TicksPerSecond="12">
  <Animation Name="walk_cycle" Target="SPATH:MODEL/walker" Loop="1">
    <Timeline>0 3 6 9 12</Timeline>
    <SegSwitchInterpolator Name="frames">"SPATH:MODEL/walker/frames/f1" "SPATH:MODEL/walker/frames/f2" "SPATH:MODEL/walker/frames/f3" "SPATH:MODEL/walker/frames/f4" "SPATH:MODEL/walker/frames/f1"</SegSwitchInterpolator>
  </Animation>
</Animdef>
