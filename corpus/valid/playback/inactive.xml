<?xml version="1.0" encoding="UTF-8"?>
<!-- Active 0: the animation does not start with the program; it waits for
     the sensor, which activates it when the button is clicked. Active 1 is
     the default, written out on the second animation. -->
<Animdef TicksPerSecond="10">
  <Animation Name="eject" Target="SPATH:MODEL/player/tray" Active="0">
    <Timeline>0 15</Timeline>
    <PosInterpolator Name="slide">[0 0 0] [0 0 0.15]</PosInterpolator>
  </Animation>
  <Animation Name="idle_light" Target="SPATH:MODEL/player/led" Active="1" Loop="1">
    <Timeline>0 10 20</Timeline>
    <ColorInterpolator Name="pulse">[0 0.2 0] [0 1 0] [0 0.2 0]</ColorInterpolator>
  </Animation>
  <Sensor Name="eject_button">
    <Condition Target="SPATH:MODEL/player/button" Event="ONLCLICK"/>
    <Action Target="ANIM:eject" Type="ACTIVATE"/>
  </Sensor>
</Animdef>
