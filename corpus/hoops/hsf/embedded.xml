<?xml version="1.0" encoding="UTF-8"?>
<Animdef xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.openhsf.org/specification/extensions/published/hsfanimation.xsd" Name="embedded" Version="" Vendor="" TicksPerSecond="10" Delay="0">
  <TargetObject Name="lid" Path="SPATH:MODEL/box/lid" Pivot="[0.000000 1.000000 0.000000]" Collision="0"/>
  <Animation Target="TOB:lid" Name="0" Loop="0" Delay="0">
    <Timeline>0 20 40</Timeline>
    <PosInterpolator Name="0">[0.000000 0.000000 0.000000] [b 0.000000 2.000000 0.000000] [0.000000 2.000000 1.000000]</PosInterpolator>
    <QuatRotInterpolator Name="1">[b 0.000000 0.000000 0.000000 1.000000] [ l 0.707107 0.000000 0.000000 0.707107] [ 0.707107 0.000000 0.000000 0.707107]</QuatRotInterpolator>
  </Animation>
  <Sensor Name="s0" Active="1">
    <Condition Target="SPATH:MODEL/box/button" Invert="0" Event="ONLCLICK"/>
    <Action Target="ANIM:0" Type="RESTART"/>
  </Sensor>
</Animdef>
