<?xml version="1.0" encoding="UTF-8"?>
<!-- Kochanek-Bartels keys: bare t uses tension, continuity and bias 0
     (Catmull-Rom); [t T C B] sets them: a tight corner at the second key,
     an overshooting bias at the third. -->
<Animdef TicksPerSecond="10">
  <Animation Name="drone" Target="SPATH:MODEL/drone">
    <Timeline>0 10 20 30</Timeline>
    <PosInterpolator Name="route">[t 0 0 0] [[t 0.8 0 0] 2 1 0] [[t 0 -0.25 0.5] 4 0 1] [t 6 0 0]</PosInterpolator>
  </Animation>
</Animdef>
