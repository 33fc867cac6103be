<?xml version="1.0" encoding="UTF-8"?>
<!-- A sensor that starts inactive and is armed 30 ticks after the first
     click. HOOPS services activation delays only for sensors that are active
     by default, so there the second sensor is never armed. -->
<Animdef>
  <Animation Name="ring" Target="SPATH:MODEL/bell" Active="0">
    <Timeline>0 5</Timeline>
    <AxisRotInterpolator Name="swing">0 20</AxisRotInterpolator>
  </Animation>
  <Sensor Name="second" Active="0">
    <Condition Target="SPATH:MODEL/bell" Event="ONLCLICK"/>
    <Action Target="ANIM:ring" Type="CONTINUE"/>
  </Sensor>
  <Sensor Name="first">
    <Condition Target="SPATH:MODEL/rope" Event="ONLCLICK"/>
    <Action Target="SSR:second" Type="ACTIVATE" Value="30"/>
  </Sensor>
</Animdef>
