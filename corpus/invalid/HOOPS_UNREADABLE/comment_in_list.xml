<?xml version="1.0" encoding="UTF-8"?>
<!-- A comment among the ticks of a Timeline. HOOPS stops reading list items
     at the first markup, so there the Timeline has one tick. -->
<Animdef>
  <Animation Name="blink" Target="SPATH:MODEL/led">
    <Timeline>0 <!-- off at --> 10</Timeline>
    <ColorInterpolator Name="dim">[1 0 0] [0 0 0]</ColorInterpolator>
  </Animation>
</Animdef>
