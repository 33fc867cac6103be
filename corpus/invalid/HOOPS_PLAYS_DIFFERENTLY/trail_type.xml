<?xml version="1.0" encoding="UTF-8"?>
<!-- A trail drawn over the whole path from the start (Type full). HOOPS draws
     every trail forward, growing with the current position. -->
<Animdef>
  <Animation Name="orbit" Target="SPATH:MODEL/moon">
    <Timeline>0 10 20</Timeline>
    <TrailInterpolator Name="path" Type="full">[1 0 0] [0 0 1] [-1 0 0]</TrailInterpolator>
  </Animation>
</Animdef>
