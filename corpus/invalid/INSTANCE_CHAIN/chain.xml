<?xml version="1.0" encoding="UTF-8"?>
<!-- "key3" instances "key2", which is itself an instance of "key1". An
     instance cannot be instanced: point InstanceOf at key1. INSTANCE_CHAIN,
     naming the chain key3 -> key2 -> key1. -->
<Animdef TicksPerSecond="10">
  <Animation Name="key1" Target="SPATH:MODEL/piano/key1">
    <Timeline>0 1 3</Timeline>
    <AxisRotInterpolator Name="press" Modifiers="[v 1 0 0]">0 -4 0</AxisRotInterpolator>
  </Animation>
  <Animation Name="key2" Target="SPATH:MODEL/piano/key2" InstanceOf="key1"/>
  <Animation Name="key3" Target="SPATH:MODEL/piano/key3" InstanceOf="key2"/>
</Animdef>
