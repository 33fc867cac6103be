<?xml version="1.0" encoding="UTF-8"?>
<!-- An Animation animates an object, but this one's Target names another
     animation (ANIM:), which cannot be moved. TARGET_KIND. -->
<Animdef TicksPerSecond="10">
  <Animation Name="slide" Target="SPATH:MODEL/drawer">
    <Timeline>0 10</Timeline>
    <PosInterpolator Name="out">[0 0 0] [0 0 0.3]</PosInterpolator>
  </Animation>
  <Animation Name="slide_back" Target="ANIM:slide">
    <Timeline>0 10</Timeline>
    <PosInterpolator Name="in">[0 0 0.3] [0 0 0]</PosInterpolator>
  </Animation>
</Animdef>
