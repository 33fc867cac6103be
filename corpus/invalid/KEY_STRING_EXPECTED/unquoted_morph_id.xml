<?xml version="1.0" encoding="UTF-8"?>
<!-- A discrete morph key with its id unquoted, [d 2]: morph ids are
     strings, [d "SPATH:2"]; HOOPS reads the unquoted form as 0.
     KEY_STRING_EXPECTED. -->
<Animdef TicksPerSecond="10">
  <Animation Name="breathe" Target="TID:42">
    <Timeline>0 10 20</Timeline>
    <VertexMorphInterpolator Name="lungs">"SPATH:0" "SPATH:1" [d 2]</VertexMorphInterpolator>
  </Animation>
</Animdef>
