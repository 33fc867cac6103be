<?xml version="1.0" encoding="UTF-8"?>
<!-- Comments are kept where XML allows them: before and after the root and between elements.
     XML forbids two hyphens inside a comment, which HOOPS reads: here - - gets a space. -->
<Animdef Name="notes" TicksPerSecond="10" Delay="0">
  <!-- the lid first -->
  <TargetObject Name="lid" Path="SPATH:MODEL/lid">
    <!-- no Pivot yet -->
  </TargetObject>
  <Animation Target="TOB:lid" Name="0" Loop="0" Delay="0">
    <Timeline>0 10</Timeline>
    <!-- opens by 90 degrees -->
    <AxisRotInterpolator Name="0" Modifiers="[v 1.000000 0.000000 0.000000]">0.000000 90.000000</AxisRotInterpolator>
    <!-- last child -->
  </Animation>
</Animdef>
<!-- end of file - -->
