<?xml version="1.0" encoding="UTF-8"?>
<!-- The second colour is written in bytes (255 128 0) instead of in 0..1
     (1 0.5 0). KEY_COLOR_RANGE, a warning, made an error by the .args. -->
<Animdef TicksPerSecond="10">
  <Animation Name="glow" Target="SPATH:MODEL/forge/bar">
    <Timeline>0 50</Timeline>
    <ColorInterpolator Name="heat" GeomType="faces">[0.3 0.3 0.3] [255 128 0]</ColorInterpolator>
  </Animation>
</Animdef>
