<?xml version="1.0" encoding="UTF-8"?>
<!-- The sensor has an action but no condition, so nothing ever triggers
     it. SENSOR_NO_CONDITION (a warning, made an error by -Werror). -->
<Animdef TicksPerSecond="10">
  <Animation Name="wave" Target="SPATH:MODEL/robot/arm" Active="0">
    <Timeline>0 5 10</Timeline>
    <AxisRotInterpolator Name="wrist">0 30 0</AxisRotInterpolator>
  </Animation>
  <Sensor Name="greet">
    <Action Target="ANIM:wave" Type="ACTIVATE"/>
  </Sensor>
</Animdef>
