<?xml version="1.0" encoding="UTF-8"?>
<!-- Stress shown through a colour map: UseFIndex 1 reads each morph value
     as a colour-map index. The Modifiers default d makes every key discrete
     (load steps), and one key says [d ...] itself. -->
<Animdef TicksPerSecond="10">
  <TargetObject Name="beam" Path="SPATH:MODEL/bridge/beam"/>
  <Animation Name="load_steps" Target="TOB:beam">
    <Timeline>0 10 20 30</Timeline>
    <ColorMorphInterpolator Name="stress" UseFIndex="1" Modifiers="d">"SPATH:0" "SPATH:1" [d "SPATH:2"] "SPATH:3"</ColorMorphInterpolator>
  </Animation>
</Animdef>
