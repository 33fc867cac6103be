<?xml version="1.0" encoding="UTF-8"?>
<!-- "tick" instances "tock" and "tock" instances "tick": neither defines a
     Timeline. INSTANCE_CYCLE, reported once, at "tick". -->
<Animdef TicksPerSecond="10">
  <Animation Name="tick" Target="SPATH:MODEL/clock/pendulum" InstanceOf="tock"/>
  <Animation Name="tock" Target="SPATH:MODEL/clock/pendulum" InstanceOf="tick"/>
</Animdef>
