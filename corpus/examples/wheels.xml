<?xml version="1.0" encoding="UTF-8"?>
<!-- A car driving with four spinning wheels, as a nested hierarchy: the
     parent animation "car" moves the body 8 units along x in 4 seconds,
     and has one child per wheel. Only the front-left wheel's child,
     "spin", has keys (a roll about the axle, z, of -1200 degrees: -30
     degrees a tick); the three other wheels are instances of it
     (InstanceOf="car/spin") on their own targets, so all four share one
     definition. Each wheel turns about its hub, its TargetObject's Pivot.
     Look at ticks 0 (body at x 0, wheels unturned), 5 (x 1, wheels at
     -150 degrees, rotation z -0.965926 w 0.258819), 10 (x 2, -300 degrees,
     z -0.5 w -0.866025) and 20 (x 4, half-way, -600 degrees, z 0.866025
     w 0.5), the same rotation on all four wheels; at 40 all five stop. -->
<Animdef TicksPerSecond="10">
  <TargetObject Name="body" Path="SPATH:MODEL/car"/>
  <TargetObject Name="wheel_fl" Path="SPATH:MODEL/car/wheel_fl" Pivot="[1.3 0.4 0.8]"/>
  <TargetObject Name="wheel_fr" Path="SPATH:MODEL/car/wheel_fr" Pivot="[1.3 0.4 -0.8]"/>
  <TargetObject Name="wheel_rl" Path="SPATH:MODEL/car/wheel_rl" Pivot="[-1.3 0.4 0.8]"/>
  <TargetObject Name="wheel_rr" Path="SPATH:MODEL/car/wheel_rr" Pivot="[-1.3 0.4 -0.8]"/>
  <Animation Name="car" Target="TOB:body">
    <Timeline>0 40</Timeline>
    <PosInterpolator Name="drive">[0 0 0] [8 0 0]</PosInterpolator>
    <Animation Name="spin" Target="TOB:wheel_fl">
      <Timeline>0 40</Timeline>
      <AxisRotInterpolator Name="roll" Modifiers="[v 0 0 1]">0 -1200</AxisRotInterpolator>
    </Animation>
    <Animation Name="spin_fr" Target="TOB:wheel_fr" InstanceOf="car/spin"/>
    <Animation Name="spin_rl" Target="TOB:wheel_rl" InstanceOf="car/spin"/>
    <Animation Name="spin_rr" Target="TOB:wheel_rr" InstanceOf="car/spin"/>
  </Animation>
</Animdef>
