<?xml version="1.0" encoding="UTF-8"?>
<!-- Animdef with every root attribute: Name, Version, Vendor, TicksPerSecond,
     Delay (the whole block starts 5 ticks late), File (the stage HSF), and
     the xmlns:xsi / xsi:noNamespaceSchemaLocation pair that HOOPS writes. -->
<Animdef xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:noNamespaceSchemaLocation="http://www.openhsf.org/specification/extensions/published/hsfanimation.xsd"
         Name="showroom"
         Version="1.0"
         Vendor="Example Motors"
         TicksPerSecond="25"
         Delay="5"
         File="stages/showroom.hsf">
  <Animation Name="turntable" Target="SPATH:MODEL/turntable" Loop="1">
    <Timeline>0 250</Timeline>
    <AxisRotInterpolator Name="spin" Modifiers="[v 0 1 0]">0 360</AxisRotInterpolator>
  </Animation>
</Animdef>
