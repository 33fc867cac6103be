<?xml version="1.0" encoding="UTF-8"?>
<!-- Spherical cubic interpolation (squad): b on quaternion keys, or as the
     interpolator's Modifiers default, smooths the rotation through the
     middle keys. A space after the bracket is allowed, as HOOPS writes it. -->
<Animdef TicksPerSecond="10">
  <Animation Name="camera_rig" Target="SPATH:MODEL/rig/head">
    <Timeline>0 10 20 30</Timeline>
    <QuatRotInterpolator Name="pan" Modifiers="b">[ 0 0 0 1] [ 0 0.382683 0 0.923880] [ 0 0.707107 0 0.707107] [ 0 0.923880 0 0.382683]</QuatRotInterpolator>
  </Animation>
  <Animation Name="wrist" Target="SPATH:MODEL/rig/wrist">
    <Timeline>0 10 20</Timeline>
    <QuatRotInterpolator Name="twist">[b 0 0 0 1] [b 0 0 0.258819 0.965926] [0 0 0.5 0.866025]</QuatRotInterpolator>
  </Animation>
</Animdef>
