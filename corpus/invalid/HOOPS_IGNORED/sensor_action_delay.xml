<?xml version="1.0" encoding="UTF-8"?>
<!-- A sensor armed 10 ticks after playback starts, and an action run 5 ticks
     after the click. HOOPS has no Delay on sensors or actions and does both
     at once. -->
<Animdef>
  <Animation Name="wave" Target="SPATH:MODEL/flag" Active="0">
    <Timeline>0 10</Timeline>
    <AxisRotInterpolator Name="flutter">0 30</AxisRotInterpolator>
  </Animation>
  <Sensor Name="flagpole" Delay="10">
    <Condition Target="SPATH:MODEL/flag" Event="ONLCLICK"/>
    <Action Target="ANIM:wave" Type="CONTINUE" Delay="5"/>
  </Sensor>
</Animdef>
