<?xml version="1.0" encoding="UTF-8"?>
<!-- Camera targets: a segment path ending in POSITION drives the camera
     position of the scene (the view direction is kept), one ending in TARGET
     drives the point the camera looks at. -->
<Animdef TicksPerSecond="100">
  <Animation Name="dolly" Target="SPATH:SCENE/POSITION">
    <Timeline>0 100 200</Timeline>
    <PosInterpolator Name="path">[0 2 10] [b 5 3 8] [10 2 0]</PosInterpolator>
  </Animation>
  <Animation Name="look" Target="SPATH:SCENE/TARGET">
    <Timeline>0 200</Timeline>
    <PosInterpolator Name="aim">[0 0 0] [0 1 0]</PosInterpolator>
  </Animation>
</Animdef>
