<?xml version="1.0" encoding="UTF-8"?>
<!-- The Timeline's Modifiers attribute sets the velocity curve of all its
     entries (b: smooth); the entry [l 30] overrides it for itself. -->
<Animdef TicksPerSecond="10">
  <Animation Name="swing" Target="SPATH:MODEL/crane/hook">
    <Timeline Modifiers="b">0 15 [l 30] 45</Timeline>
    <AxisRotInterpolator Name="sway" Modifiers="v 0 0 1">-10 10 -10 10</AxisRotInterpolator>
  </Animation>
</Animdef>
