<?xml version="1.0" encoding="UTF-8"?>
<!-- A nested animation with its own Delay, and one with Active="0" that waits
     here for a sensor, script or API call. HOOPS ignores both attributes on
     nested animations and plays both with their parent from its first
     tick. -->
<Animdef>
  <Animation Name="robot" Target="SPATH:MODEL/robot">
    <Timeline>0 30</Timeline>
    <PosInterpolator Name="walk">[0 0 0] [3 0 0]</PosInterpolator>
    <Animation Name="wave" Target="SPATH:MODEL/robot/arm" Delay="10">
      <Timeline>0 10</Timeline>
      <AxisRotInterpolator Name="raise">0 90</AxisRotInterpolator>
    </Animation>
    <Animation Name="blink" Target="SPATH:MODEL/robot/eyes" Active="0">
      <Timeline>0 2</Timeline>
      <ScaleInterpolator Name="shut">[1 1 1] [1 0.1 1]</ScaleInterpolator>
    </Animation>
  </Animation>
</Animdef>
