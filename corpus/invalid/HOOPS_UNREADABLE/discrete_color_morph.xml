<?xml version="1.0" encoding="UTF-8"?>
<!-- A discrete ColorMorph key without UseFIndex="1". HOOPS crashes on it. -->
<Animdef>
  <Animation Name="heat" Target="TID:7">
    <Timeline>0 10 20</Timeline>
    <ColorMorphInterpolator Name="stress">"SPATH:0" [d "SPATH:1"] "SPATH:2"</ColorMorphInterpolator>
  </Animation>
</Animdef>
