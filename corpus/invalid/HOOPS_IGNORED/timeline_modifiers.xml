<?xml version="1.0" encoding="UTF-8"?>
<!-- A Timeline whose Modifiers ease the velocity curve. HOOPS has no
     timeline modifiers and plays the ticks at constant speed. -->
<Animdef>
  <Animation Name="drawer" Target="SPATH:MODEL/desk/drawer">
    <Timeline Modifiers="ea">0 15</Timeline>
    <PosInterpolator Name="open">[0 0 0] [0 0 0.4]</PosInterpolator>
  </Animation>
</Animdef>
