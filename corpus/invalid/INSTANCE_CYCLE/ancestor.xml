<?xml version="1.0" encoding="UTF-8"?>
<!-- The nested "echo" instances its own parent "wave". An animation cannot
     instance itself or an animation that encloses it. INSTANCE_CYCLE. -->
<Animdef TicksPerSecond="10">
  <Animation Name="wave" Target="SPATH:MODEL/flag">
    <Timeline>0 10 20</Timeline>
    <AxisRotInterpolator Name="flutter">0 10 0</AxisRotInterpolator>
    <Animation Name="echo" Target="SPATH:MODEL/flag/tip" InstanceOf="wave"/>
  </Animation>
</Animdef>
