<?xml version="1.0" encoding="UTF-8"?>
<!-- The accepted spellings ONCLICK and ONANINIMRUNNING (each noted). HOOPS's
     reader knows only ONLCLICK and ONANIMRUNNING and drops both conditions,
     so there the sensor fires on no click. -->
<Animdef>
  <Animation Name="glow" Target="SPATH:MODEL/lamp" Active="0">
    <Timeline>0 10</Timeline>
    <ColorInterpolator Name="warm">[0.2 0.2 0.2] [1 0.9 0.6]</ColorInterpolator>
  </Animation>
  <Animation Name="idle" Target="SPATH:MODEL/lamp/shade" Loop="1">
    <Timeline>0 40</Timeline>
    <AxisRotInterpolator Name="sway">0 360</AxisRotInterpolator>
  </Animation>
  <Sensor Name="switch">
    <Condition Target="SPATH:MODEL/lamp" Event="ONCLICK"/>
    <Condition Target="ANIM:idle" Event="ONANINIMRUNNING"/>
    <Action Target="ANIM:glow" Type="CONTINUE"/>
  </Sensor>
</Animdef>
