<?xml version="1.0" encoding="UTF-8"?>
<!-- BehaviorManager as the root element: the synonym of Animdef that HOOPS
     also registers, with the same attributes. -->
<BehaviorManager Name="lamp" TicksPerSecond="10">
  <Animation Name="blink" Target="SPATH:MODEL/lamp/bulb" Loop="1">
    <Timeline>0 5 10</Timeline>
    <ColorInterpolator Name="glow" Type="diffuse" GeomType="faces">[1 1 0.6] [0.2 0.2 0.1] [1 1 0.6]</ColorInterpolator>
  </Animation>
</BehaviorManager>
