<?xml version="1.0" encoding="UTF-8"?>
<!-- Segment switch keys written as frame numbers: each key of a
     SegSwitchInterpolator names the segment to show, as a quoted path.
     KEY_STRING_EXPECTED on the second and third keys. -->
<Animdef TicksPerSecond="12">
  <Animation Name="walk_cycle" Target="SPATH:MODEL/walker" Loop="1">
    <Timeline>0 3 6</Timeline>
    <SegSwitchInterpolator Name="frames">"SPATH:MODEL/walker/frames/f1" 2 3</SegSwitchInterpolator>
  </Animation>
</Animdef>
