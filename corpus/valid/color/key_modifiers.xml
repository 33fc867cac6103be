<?xml version="1.0" encoding="UTF-8"?>
<!-- Colour keys with a leading single-letter modifier: c (constant, which
     HOOPS tolerates on colour keys) and l, and l as the Modifiers default. -->
<Animdef TicksPerSecond="10">
  <Animation Name="dusk" Target="SPATH:MODEL/sky">
    <Timeline>0 30 60</Timeline>
    <ColorInterpolator Name="tint" Modifiers="l" Type="diffuse" GeomType="faces">[c 0.5 0.7 1] [l 1 0.5 0.3] [0.1 0.1 0.3]</ColorInterpolator>
  </Animation>
</Animdef>
