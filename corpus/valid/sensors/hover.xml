<?xml version="1.0" encoding="UTF-8"?>
<!-- ONMOUSEENTER and ONMOUSELEAVE: the button glows while the pointer is
     over it. Entering starts the glow; leaving stops it and rewinds it. -->
<Animdef TicksPerSecond="10">
  <Animation Name="glow" Target="SPATH:MODEL/ui/button" Active="0">
    <Timeline>0 5</Timeline>
    <ColorInterpolator Name="light" GeomType="faces">[0.4 0.4 0.4] [0.4 0.7 1]</ColorInterpolator>
  </Animation>
  <Sensor Name="enter">
    <Condition Target="SPATH:MODEL/ui/button" Event="ONMOUSEENTER"/>
    <Action Target="ANIM:glow" Type="RESTART"/>
  </Sensor>
  <Sensor Name="leave">
    <Condition Target="SPATH:MODEL/ui/button" Event="ONMOUSELEAVE"/>
    <Action Target="ANIM:glow" Type="RESET"/>
  </Sensor>
</Animdef>
