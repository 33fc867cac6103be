<?xml version="1.0" encoding="UTF-8"?>
<!-- RGB keys in 0..1 on the diffuse component (the default Type) of faces:
     a traffic light going green, amber, red. -->
<Animdef TicksPerSecond="10">
  <Animation Name="cycle" Target="SPATH:MODEL/street/light" Loop="1">
    <Timeline>0 40 50 90</Timeline>
    <ColorInterpolator Name="lamp" GeomType="faces">[0 0.8 0.2] [1 0.75 0] [0.9 0.1 0.1] [0 0.8 0.2]</ColorInterpolator>
  </Animation>
</Animdef>
