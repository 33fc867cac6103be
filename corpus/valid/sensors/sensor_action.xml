<?xml version="1.0" encoding="UTF-8"?>
<!-- DOACTION raises a user event carrying its Value; a Condition with
     ONSENSORACTION and the same Value reacts to it (its Target is not
     used). One click thus both rings the bell and lights the lamp. -->
<Animdef TicksPerSecond="10">
  <Animation Name="ring" Target="SPATH:MODEL/door/bell" Active="0">
    <Timeline>0 2 4 6</Timeline>
    <AxisRotInterpolator Name="shake">0 15 -15 0</AxisRotInterpolator>
  </Animation>
  <Animation Name="lamp" Target="SPATH:MODEL/door/lamp" Active="0">
    <Timeline>0 10</Timeline>
    <ColorInterpolator Name="on">[0.1 0.1 0.1] [1 0.9 0.6]</ColorInterpolator>
  </Animation>
  <Sensor Name="bell_push">
    <Condition Target="SPATH:MODEL/door/bell_push" Event="ONLCLICK"/>
    <Action Target="ANIM:ring" Type="ACTIVATE"/>
    <Action Type="DOACTION" Value="visitor"/>
  </Sensor>
  <Sensor Name="on_visitor">
    <Condition Event="ONSENSORACTION" Value="visitor"/>
    <Action Target="ANIM:lamp" Type="ACTIVATE"/>
  </Sensor>
</Animdef>
