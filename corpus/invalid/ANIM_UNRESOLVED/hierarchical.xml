<?xml version="1.0" encoding="UTF-8"?>
<!-- A sensor addresses the nested animation door/hinge, misspelt as
     door/hnge. ANIM_UNRESOLVED, suggesting door/hinge. -->
<Animdef TicksPerSecond="10">
  <Animation Name="door" Target="SPATH:MODEL/house/door" Active="0">
    <Animation Name="hinge">
      <Timeline>0 20</Timeline>
      <AxisRotInterpolator Name="swing" Modifiers="[v 0 1 0]">0 80</AxisRotInterpolator>
    </Animation>
  </Animation>
  <Sensor Name="knock">
    <Condition Target="SPATH:MODEL/house/door" Event="ONLCLICK"/>
    <Action Target="ANIM:door/hnge" Type="RESTART"/>
  </Sensor>
</Animdef>
