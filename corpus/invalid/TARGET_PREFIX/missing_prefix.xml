<?xml version="1.0" encoding="UTF-8"?>
<!-- The Target is a segment path written without its SPATH: prefix. HOOPS
     gives such a target no segment and animates nothing. TARGET_PREFIX, with
     the hint to write SPATH:MODEL/crane/boom. -->
<Animdef TicksPerSecond="10">
  <Animation Name="raise" Target="MODEL/crane/boom">
    <Timeline>0 30</Timeline>
    <AxisRotInterpolator Name="luff" Modifiers="[v 1 0 0]">0 -35</AxisRotInterpolator>
  </Animation>
</Animdef>
