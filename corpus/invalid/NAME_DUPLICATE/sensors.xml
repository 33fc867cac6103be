<?xml version="1.0" encoding="UTF-8"?>
<!-- Two sensors called "toggle", so SSR:toggle cannot tell them apart.
     NAME_DUPLICATE at the second. -->
<Animdef TicksPerSecond="10">
  <Animation Name="lamp_on" Target="SPATH:MODEL/desk/lamp" Active="0">
    <Timeline>0 5</Timeline>
    <ColorInterpolator Name="glow">[0.1 0.1 0.1] [1 1 0.8]</ColorInterpolator>
  </Animation>
  <Sensor Name="toggle">
    <Condition Target="SPATH:MODEL/desk/switch" Event="ONLCLICK"/>
    <Action Target="ANIM:lamp_on" Type="RESTART"/>
  </Sensor>
  <Sensor Name="toggle">
    <Condition Target="SPATH:MODEL/desk/lamp" Event="ONLCLICK"/>
    <Action Target="ANIM:lamp_on" Type="RESET"/>
  </Sensor>
</Animdef>
