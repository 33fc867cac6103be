<?xml version="1.0" encoding="UTF-8"?>
<!-- A sensor fires when all its conditions hold. A click and the end of an
     animation each happen at an instant, never together, so this sensor
     never fires. SENSOR_TWO_EDGES (a warning, made an error by -Werror). -->
<Animdef TicksPerSecond="10">
  <Animation Name="open" Target="SPATH:MODEL/safe/door">
    <Timeline>0 20</Timeline>
    <AxisRotInterpolator Name="swing" Modifiers="[v 0 1 0]">0 110</AxisRotInterpolator>
  </Animation>
  <Animation Name="lift_tray" Target="SPATH:MODEL/safe/tray" Active="0">
    <Timeline>0 10</Timeline>
    <PosInterpolator Name="up">[0 0 0] [0 0.1 0]</PosInterpolator>
  </Animation>
  <Sensor Name="tray">
    <Condition Target="SPATH:MODEL/safe/tray" Event="ONLCLICK"/>
    <Condition Target="ANIM:open" Event="ONANIMFINISHED"/>
    <Action Target="ANIM:lift_tray" Type="ACTIVATE"/>
  </Sensor>
</Animdef>
