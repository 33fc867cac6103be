<?xml version="1.0" encoding="UTF-8"?>
<!-- A character reference in a segment path and an entity reference in key
     content. HOOPS decodes no references and reads them as written. -->
<Animdef>
  <Animation Name="salt" Target="SPATH:MODEL/salt&#38;pepper">
    <Timeline>0 10</Timeline>
    <SegSwitchInterpolator Name="show">"SPATH:MODEL/a&amp;b" "SPATH:MODEL/c"</SegSwitchInterpolator>
  </Animation>
</Animdef>
