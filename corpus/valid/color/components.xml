<?xml version="1.0" encoding="UTF-8"?>
<!-- Every colour component: Type diffuse, specular, transmission and all,
     with GeomType lists separated by commas or blanks. -->
<Animdef TicksPerSecond="10">
  <Animation Name="metal" Target="SPATH:MODEL/forge/bar">
    <Timeline>0 50</Timeline>
    <ColorInterpolator Name="glow" Type="diffuse" GeomType="faces,edges">[0.3 0.3 0.3] [1 0.4 0]</ColorInterpolator>
    <ColorInterpolator Name="shine" Type="specular" GeomType="faces">[1 1 1] [1 0.8 0.5]</ColorInterpolator>
  </Animation>
  <Animation Name="glass" Target="SPATH:MODEL/forge/window">
    <Timeline>0 50</Timeline>
    <ColorInterpolator Name="fog" Type="transmission" GeomType="faces">[0.9 0.9 0.9] [0.2 0.2 0.2]</ColorInterpolator>
  </Animation>
  <Animation Name="sign" Target="SPATH:MODEL/forge/sign">
    <Timeline>0 50</Timeline>
    <ColorInterpolator Name="paint" Type="all" GeomType="lines markers">[0 0 1] [1 1 0]</ColorInterpolator>
  </Animation>
</Animdef>
