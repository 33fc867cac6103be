<?xml version="1.0" encoding="UTF-8"?>
<!-- Creating instances: each key is "segment to create$$segment to
     include$$colour". At each key the previous copy is deleted and the new
     one created, including the library part, in the given colour. -->
<Animdef TicksPerSecond="10">
  <Animation Name="assemble" Target="SPATH:MODEL/copies">
    <Timeline>0 10 20</Timeline>
    <InstanceCreateInterpolator Name="bolts">"SPATH:MODEL/copies/c1$$SPATH:MODEL/library/bolt$$faces = red" "SPATH:MODEL/copies/c2$$SPATH:MODEL/library/bolt$$faces = green" "SPATH:MODEL/copies/c3$$SPATH:MODEL/library/nut$$faces = blue, edges = black"</InstanceCreateInterpolator>
  </Animation>
</Animdef>
