<?xml version="1.0" encoding="UTF-8"?>
<!-- Kochanek-Bartels keys, plain and with tension, continuity and bias. HOOPS
     has no TCB spline and plays these segments linear. -->
<Animdef>
  <Animation Name="fly" Target="SPATH:MODEL/bird">
    <Timeline>0 10 20 30</Timeline>
    <PosInterpolator Name="route">[t 0 0 0] [[t 0.5 0 0] 1 1 0] [2 0 0] [3 1 0]</PosInterpolator>
  </Animation>
</Animdef>
