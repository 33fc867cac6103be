<?xml version="1.0" encoding="UTF-8"?>
<!-- InstanceOf takes a hierarchical name: the second wheel reuses the
     nested animation car/front_wheel on its own target. -->
<Animdef TicksPerSecond="10">
  <Animation Name="car" Target="SPATH:MODEL/car/body">
    <Timeline>0 50</Timeline>
    <PosInterpolator Name="drive">[0 0 0] [5 0 0]</PosInterpolator>
    <Animation Name="front_wheel" Target="SPATH:MODEL/car/body/wheel_front">
      <Timeline>0 50</Timeline>
      <AxisRotInterpolator Name="roll">0 -720</AxisRotInterpolator>
    </Animation>
  </Animation>
  <Animation Name="rear_wheel" Target="SPATH:MODEL/car/body/wheel_rear" InstanceOf="car/front_wheel"/>
</Animdef>
