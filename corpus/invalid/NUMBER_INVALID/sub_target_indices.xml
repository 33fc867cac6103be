<?xml version="1.0" encoding="UTF-8"?>
<!-- SubTarget Indices count faces, vertices and edges from 0 and are
     stored in 32 bits: -1 (meant as "the last one") and 4294967296 are
     refused, once per SubTarget. NUMBER_INVALID. -->
<Animdef TicksPerSecond="10">
  <TargetObject Name="panel" Path="SPATH:MODEL/dashboard/panel">
    <SubTarget Name="warning" Type="FACES" Indices="12 13 -1"/>
    <SubTarget Name="corners" Type="VERTICES" Indices="0 7 4294967296 -2"/>
  </TargetObject>
  <Animation Name="flash" Target="TOB:panel">
    <Timeline>0 4</Timeline>
    <ColorInterpolator Name="alarm" GeomType="faces">[1 0 0] [1 1 1]</ColorInterpolator>
  </Animation>
</Animdef>
