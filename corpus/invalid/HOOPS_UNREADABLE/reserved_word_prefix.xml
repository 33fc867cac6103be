<?xml version="1.0" encoding="UTF-8"?>
<!-- Segments whose names begin with the letters MODEL and SCENE. HOOPS expands
     any path that begins with those letters, reading MODELS/x as the model
     segment followed by S/x. -->
<Animdef>
  <Animation Name="a" Target="SPATH:MODELS/shelf">
    <Timeline>0 10</Timeline>
    <PosInterpolator Name="slide">[0 0 0] [1 0 0]</PosInterpolator>
  </Animation>
  <Animation Name="b" Target="SPATH:SCENERY/tree">
    <Timeline>0 10</Timeline>
    <ScaleInterpolator Name="grow">[1 1 1] [2 2 2]</ScaleInterpolator>
  </Animation>
</Animdef>
