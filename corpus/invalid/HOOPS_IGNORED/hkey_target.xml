<?xml version="1.0" encoding="UTF-8"?>
<!-- An animation that targets a segment by its HOOPS key. HKEY: is documented
     by HOOPS but not implemented, so there it animates nothing. -->
<Animdef>
  <Animation Name="lift" Target="HKEY:-1296">
    <Timeline>0 10</Timeline>
    <PosInterpolator Name="up">[0 0 0] [0 1 0]</PosInterpolator>
  </Animation>
</Animdef>
