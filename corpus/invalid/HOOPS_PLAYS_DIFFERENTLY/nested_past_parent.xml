<?xml version="1.0" encoding="UTF-8"?>
<!-- A nested animation that ends at tick 40, after its parent at tick 20.
     HOOPS stops updating nested animations when their top-level animation
     finishes, so there the flag stops halfway. -->
<Animdef>
  <Animation Name="hoist" Target="SPATH:MODEL/mast">
    <Timeline>0 20</Timeline>
    <PosInterpolator Name="rise">[0 0 0] [0 1 0]</PosInterpolator>
    <Animation Name="flag" Target="SPATH:MODEL/mast/flag">
      <Timeline>0 40</Timeline>
      <PosInterpolator Name="up">[0 0 0] [0 4 0]</PosInterpolator>
    </Animation>
  </Animation>
</Animdef>
