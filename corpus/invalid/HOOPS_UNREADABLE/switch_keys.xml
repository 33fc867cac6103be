<?xml version="1.0" encoding="UTF-8"?>
<!-- A segment switch with a discrete key in brackets, and a vertex morph with
     an unquoted id in brackets. HOOPS strips only surrounding quotes from
     switch keys and reads the brackets into the path, and it reads an
     unquoted morph id in brackets as 0. -->
<Animdef>
  <Animation Name="pages" Target="SPATH:MODEL/book">
    <Timeline>0 10</Timeline>
    <SegSwitchInterpolator Name="flip">[d "SPATH:MODEL/book/p1"] "SPATH:MODEL/book/p2"</SegSwitchInterpolator>
  </Animation>
  <Animation Name="smile" Target="TID:12">
    <Timeline>0 10</Timeline>
    <VertexMorphInterpolator Name="mouth">[d SPATH:0] "SPATH:1"</VertexMorphInterpolator>
  </Animation>
</Animdef>
