<?xml version="1.0" encoding="UTF-8"?>
<!-- Per-vertex colours spreading over a plate, as heat would: each id names
     an array of RGB values matching the target's vertices (UseFIndex 0).
     The target is a HOOPS key (HKEY). -->
<Animdef TicksPerSecond="10">
  <Animation Name="heat" Target="HKEY:1296">
    <Timeline>0 20 40</Timeline>
    <ColorMorphInterpolator Name="plate" UseFIndex="0">"SPATH:0" "SPATH:1" "SPATH:2"</ColorMorphInterpolator>
  </Animation>
</Animdef>
