<?xml version="1.0" encoding="UTF-8"?>
<!-- Three levels of nesting, a robot arm: robot/arm/gripper. One sensor
     resets the innermost animation by its full path,
     ANIM:robot/arm/gripper; another reports when "robot" has finished. -->
<Animdef TicksPerSecond="10">
  <TargetObject Name="shoulder_joint" Path="SPATH:MODEL/robot/shoulder"/>
  <TargetObject Name="elbow_joint" Path="SPATH:MODEL/robot/shoulder/elbow" Pivot="0 -0.5 0"/>
  <TargetObject Name="jaws" Path="SPATH:MODEL/robot/shoulder/elbow/gripper"/>
  <Animation Name="robot" Target="TOB:shoulder_joint">
    <Timeline>0 30 60</Timeline>
    <AxisRotInterpolator Name="base" Modifiers="[v 0 1 0]">0 45 90</AxisRotInterpolator>
    <Animation Name="arm" Target="TOB:elbow_joint">
      <Timeline>0 20 60</Timeline>
      <AxisRotInterpolator Name="bend" Modifiers="[v 0 0 1]">0 -40 -60</AxisRotInterpolator>
      <Animation Name="gripper" Target="TOB:jaws">
        <Timeline>40 50 60</Timeline>
        <ScaleInterpolator Name="close">[1 1 1] [0.6 1 1] [0.4 1 1]</ScaleInterpolator>
      </Animation>
    </Animation>
  </Animation>
  <Sensor Name="report">
    <Condition Target="ANIM:robot" Event="ONANIMFINISHED"/>
    <Action Type="INFOTEXT" Value="Part picked"/>
  </Sensor>
  <Sensor Name="release">
    <Condition Target="TOB:jaws" Event="ONLCLICK"/>
    <Action Target="ANIM:robot/arm/gripper" Type="RESET"/>
  </Sensor>
</Animdef>
