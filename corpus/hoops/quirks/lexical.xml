<?xml version="1.0" encoding="UTF-8"?>
<!-- a comment with <balanced> brackets is skipped whole -->
<Animdef Name="tight" TicksPerSecond="10" Vendor="R&amp;amp;D &amp;quot;lab&amp;quot;" Version="'2'">
  <TargetObject Name="cap" Path="SPATH:MODEL/pen/cap" Collision="1"/>
  <Animation Target="TOB:cap" Name="pull" Loop="0" Delay="0" Active="1">
    <Timeline>0 5 10</Timeline>
    <PosInterpolator Name="p">[0.000000 0.000000 0.000000] [0.000000 0.500000 0.000000] [0.000000 1.000000 0.000000]</PosInterpolator>
  </Animation>
  <Sensor Name="grab" Active="1">
    <Condition Target="SPATH:MODEL/pen/cap" Invert="0" Event="ONLCLICK"/>
    <Action Target="ANIM:pull" Type="RESTART"/>
  </Sensor>
</Animdef>
