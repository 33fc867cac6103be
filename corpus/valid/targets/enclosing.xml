<?xml version="1.0" encoding="UTF-8"?>
<!-- A TargetObject that encloses its animations: "rise" has no Target and
     animates the enclosing alias TOB:piston; "cap" names its own Target,
     which wins over the enclosing alias. -->
<Animdef TicksPerSecond="10">
  <TargetObject Name="piston" Path="SPATH:MODEL/engine/piston">
    <Animation Name="rise" Loop="1" RLoop="1">
      <Timeline>0 5</Timeline>
      <PosInterpolator Name="stroke">[0 0 0] [0 0.08 0]</PosInterpolator>
    </Animation>
    <Animation Name="cap" Target="SPATH:MODEL/engine/cap">
      <Timeline>0 10</Timeline>
      <ColorInterpolator Name="heat">[0.5 0.5 0.5] [0.9 0.3 0.1]</ColorInterpolator>
    </Animation>
  </TargetObject>
</Animdef>
