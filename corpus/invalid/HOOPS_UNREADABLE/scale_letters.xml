<?xml version="1.0" encoding="UTF-8"?>
<!-- A scale key with a two-letter modifier. HOOPS tolerates one leading
     single-letter modifier on scale keys and reads further letters as 0. -->
<Animdef>
  <Animation Name="grow" Target="SPATH:MODEL/plant">
    <Timeline>0 10</Timeline>
    <ScaleInterpolator Name="up">[ea 1 1 1] [2 2 2]</ScaleInterpolator>
  </Animation>
</Animdef>
