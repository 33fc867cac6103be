<?xml version="1.0" encoding="UTF-8"?>
<!-- Vertex morphing between shells with the same vertex count, addressed by
     morph-data ids: "SPATH:0" to "SPATH:1" linearly, then [d "SPATH:2"]
     holds shape 2 and jumps. The target is an HSF tag id (TID). The second
     animation makes all its keys discrete through Modifiers. -->
<Animdef TicksPerSecond="10">
  <Animation Name="breathe" Target="TID:42">
    <Timeline>0 10 20 30</Timeline>
    <VertexMorphInterpolator Name="lungs">"SPATH:0" "SPATH:1" [d "SPATH:2"] "SPATH:0"</VertexMorphInterpolator>
  </Animation>
  <Animation Name="blink" Target="TID:43">
    <Timeline>0 2 4</Timeline>
    <VertexMorphInterpolator Name="eyelids" Modifiers="d">"SPATH:0" "SPATH:1" "SPATH:0"</VertexMorphInterpolator>
  </Animation>
</Animdef>
