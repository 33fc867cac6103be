<?xml version="1.0" encoding="UTF-8"?>
<!-- The second key names the segment to create and its colour but not the
     segment to include: instance keys have three fields,
     "create$$include$$colour". HOOPS silently drops such keys.
     KEY_INSTANCE_FIELDS. -->
<Animdef TicksPerSecond="10">
  <Animation Name="assemble" Target="SPATH:MODEL/copies">
    <Timeline>0 10</Timeline>
    <InstanceCreateInterpolator Name="bolts">"SPATH:MODEL/copies/c1$$SPATH:MODEL/library/bolt$$faces = red" "SPATH:MODEL/copies/c2$$faces = green"</InstanceCreateInterpolator>
  </Animation>
</Animdef>
