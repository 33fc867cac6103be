<?xml version="1.0" encoding="UTF-8"?>
<!-- Scale keys with a leading single-letter modifier: c (constant, which
     HOOPS tolerates on scale keys) and l, and l as the Modifiers default. -->
<Animdef TicksPerSecond="10">
  <Animation Name="inflate" Target="SPATH:MODEL/party/balloon">
    <Timeline>0 20 30</Timeline>
    <ScaleInterpolator Name="air" Modifiers="l">[c 0.2 0.2 0.2] [l 1 1.1 1] [1 1.2 1]</ScaleInterpolator>
  </Animation>
</Animdef>
