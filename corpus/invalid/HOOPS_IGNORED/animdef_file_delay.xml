<?xml version="1.0" encoding="UTF-8"?>
<!-- The block names a stage file and delays everything by 20 ticks. HOOPS
     loads no stage and never applies the Animdef's Delay: it starts the
     animation at once. -->
<Animdef Name="showroom" File="stages/showroom.hsf" Delay="20">
  <Animation Name="turntable" Target="SPATH:MODEL/turntable">
    <Timeline>0 40</Timeline>
    <AxisRotInterpolator Name="spin">0 360</AxisRotInterpolator>
  </Animation>
</Animdef>
