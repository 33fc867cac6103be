<?xml version="1.0" encoding="UTF-8"?>
<!-- The click counts only while the button is not itself animated
     (IdleOnly). HOOPS has no such flag: there the click counts even while
     the button moves. -->
<Animdef>
  <Animation Name="press" Target="SPATH:MODEL/button" Active="0">
    <Timeline>0 5 10</Timeline>
    <PosInterpolator Name="push">[0 0 0] [0 -0.1 0] [0 0 0]</PosInterpolator>
  </Animation>
  <Sensor Name="click">
    <Condition Target="SPATH:MODEL/button" Event="ONLCLICK" IdleOnly="1"/>
    <Action Target="ANIM:press" Type="CONTINUE"/>
  </Sensor>
</Animdef>
