<?xml version="1.0" encoding="UTF-8"?>
<Animdef Name="meanings" TicksPerSecond="10" Delay="0">
  <TargetObject Name="door" Path="SPATH:MODEL/house/door" Pivot="[0.500000 0.000000 0.000000]" Collision="0"/>
  <Animation Target="TOB:door" Name="swing" Loop="1" Delay="0">
    <Timeline>0 10</Timeline>
    <AxisRotInterpolator Name="0" Modifiers="[v 0.000000 1.000000 0.000000]">0.000000 90.000000</AxisRotInterpolator>
    <Animation Target="SPATH:MODEL/house/door/handle" Name="handle" Delay="0" Active="1" Loop="0">
      <Timeline>0 5</Timeline>
      <AxisRotInterpolator Name="0" Modifiers="[v 0.000000 0.000000 1.000000]">0.000000 -30.000000</AxisRotInterpolator>
    </Animation>
  </Animation>
  <Animation Name="swing2" Target="SPATH:MODEL/house/door2" InstanceOf="swing"/>
  <Sensor Name="watch" Active="1">
    <Condition Target="SPATH:MODEL/house/bell" Invert="0" Event="ONLCLICK"/>
    <Condition Target="ANIM:swing" Invert="1" Event="ONANIMRUNNING"/>
    <Action Target="ANIM:swing" Type="DEACTIVATE"/>
  </Sensor>
</Animdef>
