<?xml version="1.0" encoding="UTF-8"?>
<!-- The other trail types: backward (from the first keyframe to the target
     position) and full (from the first keyframe to the last), with default
     colour, weight and style on the second. -->
<Animdef TicksPerSecond="10">
  <Animation Name="probe" Target="SPATH:MODEL/lab/probe">
    <Timeline>0 10 20</Timeline>
    <TrailInterpolator Name="history" Type="backward" Color="lines = green" Weight="1" Style="....">[0 0 0] [l 1 1 0] [2 0 0]</TrailInterpolator>
  </Animation>
  <Animation Name="route" Target="SPATH:MODEL/lab/rover">
    <Timeline>0 10 20</Timeline>
    <TrailInterpolator Name="plan" Type="full">[0 0 0] [b 0 0 2] [2 0 2]</TrailInterpolator>
    <PosInterpolator Name="drive">[0 0 0] [b 0 0 2] [2 0 2]</PosInterpolator>
  </Animation>
</Animdef>
