<?xml version="1.0" encoding="UTF-8"?>
<!-- A sensor that stops a nested animation by its hierarchical name. HOOPS
     has no hierarchical names and finds only top-level animations, so there
     the action finds no animation. -->
<Animdef>
  <Animation Name="door" Target="SPATH:MODEL/door">
    <Timeline>0 20</Timeline>
    <AxisRotInterpolator Name="swing">0 90</AxisRotInterpolator>
    <Animation Name="handle" Target="SPATH:MODEL/door/handle">
      <Timeline>0 5</Timeline>
      <AxisRotInterpolator Name="turn" Modifiers="[v 1 0 0]">0 -45</AxisRotInterpolator>
    </Animation>
  </Animation>
  <Sensor Name="hold">
    <Condition Target="SPATH:MODEL/door/handle" Event="ONLCLICK"/>
    <Action Target="ANIM:door/handle" Type="DEACTIVATE"/>
  </Sensor>
</Animdef>
