<?xml version="1.0" encoding="UTF-8"?>
<!-- A looping animation whose only tick is 0: each cycle would last no
     time at all (HOOPS divides by zero). LOOP_ZERO_LENGTH. -->
<Animdef TicksPerSecond="10">
  <Animation Name="blink" Target="SPATH:MODEL/lamp/bulb" Loop="1">
    <Timeline>0</Timeline>
    <ColorInterpolator Name="glow">[1 1 0.6]</ColorInterpolator>
  </Animation>
</Animdef>
