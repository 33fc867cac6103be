<?xml version="1.0" encoding="UTF-8"?>
<!-- Switching rendering modes: at each key all attributes of the named style
     segment are applied to the target (shaded, wireframe, x-ray, shaded). -->
<Animdef TicksPerSecond="10">
  <Animation Name="modes" Target="SPATH:MODEL/assembly">
    <Timeline>0 20 40 60</Timeline>
    <AttSwitchInterpolator Name="styles">"SPATH:MODEL/styles/shaded" "SPATH:MODEL/styles/wireframe" "SPATH:MODEL/styles/xray" "SPATH:MODEL/styles/shaded"</AttSwitchInterpolator>
  </Animation>
</Animdef>
