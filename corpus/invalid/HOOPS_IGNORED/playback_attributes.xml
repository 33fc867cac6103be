<?xml version="1.0" encoding="UTF-8"?>
<!-- A swinging door: ping-pong looping (RLoop), a start in the middle
     (CurrentTick) and eased start and end (AccelTime, DecelTime). HOOPS has
     none of these: it plays the swing forwards only, from its beginning,
     without easing. -->
<Animdef>
  <Animation Name="swing" Target="SPATH:MODEL/door" Loop="1" RLoop="1"
      CurrentTick="10" AccelTime="5" DecelTime="5">
    <Timeline>0 20</Timeline>
    <AxisRotInterpolator Name="hinge">0 90</AxisRotInterpolator>
  </Animation>
</Animdef>
