<?xml version="1.0" encoding="UTF-8"?>
<!-- The second blade instances "spinn", which does not exist: the source
     is "spin". INSTANCE_UNRESOLVED, suggesting spin. -->
<Animdef TicksPerSecond="10">
  <Animation Name="spin" Target="SPATH:MODEL/mill/blade1" Loop="1">
    <Timeline>0 40</Timeline>
    <AxisRotInterpolator Name="turn">0 360</AxisRotInterpolator>
  </Animation>
  <Animation Name="spin2" Target="SPATH:MODEL/mill/blade2" InstanceOf="spinn"/>
</Animdef>
