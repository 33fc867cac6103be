<?xml version="1.0" encoding="UTF-8"?>
<!-- Moving a segment in the segment tree: the box is re-parented from the
     shelf onto the cart, then into the truck. The last name of each key
     path is the segment's own name. -->
<Animdef TicksPerSecond="10">
  <Animation Name="ship" Target="SPATH:MODEL/store/shelf/box">
    <Timeline>0 10 20</Timeline>
    <SegMoveInterpolator Name="relocate">"SPATH:MODEL/store/shelf/box" "SPATH:MODEL/store/cart/box" "SPATH:MODEL/yard/truck/box"</SegMoveInterpolator>
  </Animation>
</Animdef>
