<?xml version="1.0" encoding="UTF-8"?>
<!-- SegSwitchInterpolator keys are target descriptors: the third frame is
     written without SPATH:. HOOPS still finds it, by accident; the format
     requires the prefix. TARGET_PREFIX at that key. -->
<Animdef TicksPerSecond="12">
  <Animation Name="flip" Target="SPATH:MODEL/book" Loop="1">
    <Timeline>0 4 8</Timeline>
    <SegSwitchInterpolator Name="pages">"SPATH:MODEL/book/p1" "SPATH:MODEL/book/p2" "MODEL/book/p3"</SegSwitchInterpolator>
  </Animation>
</Animdef>
