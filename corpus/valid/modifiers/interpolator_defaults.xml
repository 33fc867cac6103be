<?xml version="1.0" encoding="UTF-8"?>
<!-- Modifiers attributes as defaults for all keys of an interpolator:
     "[ea] l" eases every linear segment of the position, ea alone eases the
     trail, and l makes every quaternion segment a plain SLERP. A key's own
     modifier ([b ...]) wins over the default. -->
<Animdef TicksPerSecond="10">
  <Animation Name="shuttle" Target="SPATH:MODEL/loom/shuttle" Loop="1">
    <Timeline>0 10 20</Timeline>
    <PosInterpolator Name="across" Modifiers="[ea] l">[0 0 0] [b 2 0.1 0] [4 0 0]</PosInterpolator>
    <TrailInterpolator Name="thread" Modifiers="ea" Color="lines = red">[0 0 0] [2 0.1 0] [4 0 0]</TrailInterpolator>
    <QuatRotInterpolator Name="roll" Modifiers="l">[0 0 0 1] [0.258819 0 0 0.965926] [0 0 0 1]</QuatRotInterpolator>
  </Animation>
</Animdef>
