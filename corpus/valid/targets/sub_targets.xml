<?xml version="1.0" encoding="UTF-8"?>
<!-- SubTarget children of a TargetObject, one of each Type, with Indices:
     whole shells of the segment (GEOMETRY) and individual faces, vertices and
     edges of a shell. -->
<Animdef>
  <TargetObject Name="panel" Path="SPATH:MODEL/dashboard/panel">
    <SubTarget Name="dials" Type="GEOMETRY" Indices="0 2"/>
    <SubTarget Name="warning" Type="FACES" Indices="12 13 14 15"/>
    <SubTarget Name="corners" Type="VERTICES" Indices="0 7 56 63"/>
    <SubTarget Name="outline" Type="EDGES" Indices="3 4 5"/>
  </TargetObject>
  <Animation Name="flash" Target="TOB:panel" Loop="3">
    <Timeline>0 4 8</Timeline>
    <ColorInterpolator Name="alarm" GeomType="faces">[1 0 0] [1 1 1] [1 0 0]</ColorInterpolator>
  </Animation>
</Animdef>
