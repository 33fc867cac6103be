<?xml version="1.0" encoding="UTF-8"?>
<!-- Morphing a flag: a VertexMorphInterpolator blends the flag's shell
     (HSF tag id 42) between wave shapes held as morph data "SPATH:0",
     "SPATH:1" and "SPATH:2", all with the same vertex count, and a
     ColorMorphInterpolator blends per-vertex colour arrays "SPATH:0" (dry)
     to "SPATH:1" (wet) on the same shell. Look at ticks 0 (shape 0,
     colours 0), 5 (half-way from shape 0 to 1), 10 (shape 1, colours half
     wet) and 20 (shape 2, colours 1, the end). The JSON output of
     hsfanim play shows the blends ("vertex_morph", "color_morph": from, to,
     weight); the table shows the animations' positions. -->
<Animdef TicksPerSecond="10">
  <Animation Name="wave" Target="TID:42">
    <Timeline>0 10 20</Timeline>
    <VertexMorphInterpolator Name="cloth">"SPATH:0" "SPATH:1" "SPATH:2"</VertexMorphInterpolator>
  </Animation>
  <Animation Name="soak" Target="TID:42">
    <Timeline>0 20</Timeline>
    <ColorMorphInterpolator Name="wetness" UseFIndex="0">"SPATH:0" "SPATH:1"</ColorMorphInterpolator>
  </Animation>
</Animdef>
