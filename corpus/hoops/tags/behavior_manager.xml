<?xml version="1.0" encoding="UTF-8"?>
<BehaviorManager Name="bm" Version="1.0" Vendor="Tech Soft 3D" TicksPerSecond="20" Delay="0">
  <Animation Target="SPATH:MODEL/wheel" Name="spin" Loop="1" Delay="0">
    <Timeline>0 40</Timeline>
    <AxisRotInterpolator Name="0" Modifiers="[v 0.000000 0.000000 1.000000]">0.000000 360.000000</AxisRotInterpolator>
  </Animation>
  <Sensor Name="toggle" Active="0">
    <Condition Target="SSR:toggle" Invert="0" Event="ONSENSORACTIVATED"/>
    <Condition Target="ANIM:spin" Invert="1" Event="ONANIMRUNNING"/>
    <Action Target="" Type="DOACTION" Value="spun"/>
  </Sensor>
  <Sensor Name="listen" Active="1">
    <Condition Target="" Invert="0" Event="ONSENSORACTION" Value="spun"/>
    <Action Target="SSR:toggle" Type="DEACTIVATE"/>
  </Sensor>
</BehaviorManager>
