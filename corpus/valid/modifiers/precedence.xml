<?xml version="1.0" encoding="UTF-8"?>
<!-- Where modifiers come from, highest first: the keyframe, then the
     interpolator's Modifiers, then the Timeline's. Here the Timeline asks
     for linear timing; the interpolator makes its keys splines (b), except
     the third key, which says d and holds until the next key. -->
<Animdef TicksPerSecond="10">
  <Animation Name="hummingbird" Target="SPATH:MODEL/garden/hummingbird">
    <Timeline Modifiers="l">0 10 20 30 40</Timeline>
    <PosInterpolator Name="hover" Modifiers="b">[0 1 0] [0.5 1.2 0] [d 1 1 0] [1.5 1.3 0] [2 1 0]</PosInterpolator>
  </Animation>
</Animdef>
