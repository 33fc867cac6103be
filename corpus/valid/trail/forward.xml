<?xml version="1.0" encoding="UTF-8"?>
<!-- A trail drawn as line segments in a subsegment "trail" of the target,
     with every attribute: Type forward, Color, Weight and Style. The keys
     are position keys, here a smooth spline. -->
<Animdef TicksPerSecond="10">
  <Animation Name="comet" Target="SPATH:MODEL/sky/comet">
    <Timeline>0 20 40 60</Timeline>
    <TrailInterpolator Name="tail" Type="forward" Color="lines = yellow" Weight="3" Style="- -" Modifiers="b">[0 5 0] [4 4 1] [8 2 0] [12 0 -1]</TrailInterpolator>
  </Animation>
</Animdef>
