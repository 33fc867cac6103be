<?xml version="1.0" encoding="UTF-8"?>
<!-- A timeline with one tick: the animation sets its values once, at tick
     5, and is then finished. -->
<Animdef TicksPerSecond="10">
  <Animation Name="reveal" Target="SPATH:MODEL/label">
    <Timeline>5</Timeline>
    <ColorInterpolator Name="ink" Type="all" GeomType="text">[0 0 0]</ColorInterpolator>
  </Animation>
</Animdef>
