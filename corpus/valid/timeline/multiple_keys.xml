<?xml version="1.0" encoding="UTF-8"?>
<!-- An interpolator with a whole multiple of the timeline's ticks (m = 3n:
     9 keys for 3 ticks): key j sits at timeline position j/3, so keys fall
     every 10/3 ticks; the last two lie past tick 20 and extend the last
     interval (a note, as in the specification's second example). -->
<Animdef TicksPerSecond="30">
  <Animation Name="flutter" Target="SPATH:MODEL/flag">
    <Timeline>0 10 20</Timeline>
    <AxisRotInterpolator Name="wave" Modifiers="[v 0 1 0]">0 5 10 5 0 -5 -10 -5 0</AxisRotInterpolator>
  </Animation>
</Animdef>
