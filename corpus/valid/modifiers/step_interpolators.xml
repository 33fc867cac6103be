<?xml version="1.0" encoding="UTF-8"?>
<!-- The Modifiers attribute on the step interpolators (segment and attribute
     switches, matrices, segment moves, instance creation). They hold each key
     until the next one anyway, so d (discrete) states what they do and
     changes nothing. -->
<Animdef TicksPerSecond="10">
  <Animation Name="slides" Target="SPATH:MODEL/show">
    <Timeline>0 30 60</Timeline>
    <SegSwitchInterpolator Name="pages" Modifiers="d">"SPATH:MODEL/show/p1" "SPATH:MODEL/show/p2" "SPATH:MODEL/show/p3"</SegSwitchInterpolator>
    <AttSwitchInterpolator Name="look" Modifiers="d">"SPATH:MODEL/styles/day" "SPATH:MODEL/styles/day" "SPATH:MODEL/styles/night"</AttSwitchInterpolator>
  </Animation>
  <Animation Name="pointer" Target="SPATH:MODEL/show/pointer">
    <Timeline>0 30 60</Timeline>
    <MatrixInterpolator Name="spots" Modifiers="d">[1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1] [1 0 0 0 0 1 0 0 0 0 1 0 1 0 0 1] [1 0 0 0 0 1 0 0 0 0 1 0 1 1 0 1]</MatrixInterpolator>
    <SegMoveInterpolator Name="layer" Modifiers="d">"SPATH:MODEL/show/pointer" "SPATH:MODEL/show/p2/pointer" "SPATH:MODEL/show/p3/pointer"</SegMoveInterpolator>
  </Animation>
  <Animation Name="stamps" Target="SPATH:MODEL/show/stamps">
    <Timeline>0 60</Timeline>
    <InstanceCreateInterpolator Name="seal" Modifiers="d">"SPATH:MODEL/show/stamps/s1$$SPATH:MODEL/library/seal$$faces = gold" "SPATH:MODEL/show/stamps/s2$$SPATH:MODEL/library/seal$$faces = silver"</InstanceCreateInterpolator>
  </Animation>
</Animdef>
