<?xml version="1.0" encoding="UTF-8"?>
<!-- The camera words of HOOPS's class documentation, CAMERAPOS and
     CAMERATARGET. HOOPS's code knows POSITION and TARGET only and animates
     segments named CAMERAPOS and CAMERATARGET instead of the camera. -->
<Animdef>
  <Animation Name="dolly" Target="SPATH:SCENE/CAMERAPOS">
    <Timeline>0 20</Timeline>
    <PosInterpolator Name="in">[0 0 10] [0 0 5]</PosInterpolator>
  </Animation>
  <Animation Name="look" Target="SPATH:SCENE/CAMERATARGET">
    <Timeline>0 20</Timeline>
    <PosInterpolator Name="pan">[0 0 0] [1 0 0]</PosInterpolator>
  </Animation>
</Animdef>
