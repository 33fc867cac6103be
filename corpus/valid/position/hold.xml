<?xml version="1.0" encoding="UTF-8"?>
<!-- Hold keys: * keeps the previous value. As the first key it means "start
     from wherever the target is now", so the cart moves to the dock from its
     current position; in the middle it pauses the lift at its last key. -->
<Animdef TicksPerSecond="10">
  <Animation Name="dock" Target="SPATH:MODEL/warehouse/cart" Active="0">
    <Timeline>0 30 50</Timeline>
    <PosInterpolator Name="return">* [5 0 0] [5 0 2]</PosInterpolator>
  </Animation>
  <Animation Name="lift" Target="SPATH:MODEL/warehouse/forklift/fork">
    <Timeline>0 10 30 40</Timeline>
    <PosInterpolator Name="raise">[0 0 0] [0 1 0] * [0 2 0]</PosInterpolator>
  </Animation>
  <Sensor Name="call">
    <Condition Target="SPATH:MODEL/warehouse/button" Event="ONLCLICK"/>
    <Action Target="ANIM:dock" Type="RESTART"/>
  </Sensor>
</Animdef>
