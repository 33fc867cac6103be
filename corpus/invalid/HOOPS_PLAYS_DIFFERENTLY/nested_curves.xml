<?xml version="1.0" encoding="UTF-8"?>
<!-- A nested animation with a spline key and with quaternion keys in opposite
     hemispheres. HOOPS prepares spline tangents and quaternion signs only for
     top-level animations: it plays the spline unpredictably and turns the
     long way. -->
<Animdef>
  <Animation Name="crane" Target="SPATH:MODEL/crane">
    <Timeline>0 30</Timeline>
    <AxisRotInterpolator Name="slew">0 45</AxisRotInterpolator>
    <Animation Name="hook" Target="SPATH:MODEL/crane/hook">
      <Timeline>0 10 20</Timeline>
      <PosInterpolator Name="drop">[0 0 0] [b 0 -1 0] [0 -3 0]</PosInterpolator>
      <QuatRotInterpolator Name="twist">[l 0 0 0 1] [l 0 -0.7071068 0 -0.7071068] [l 0 0 0 1]</QuatRotInterpolator>
    </Animation>
  </Animation>
</Animdef>
