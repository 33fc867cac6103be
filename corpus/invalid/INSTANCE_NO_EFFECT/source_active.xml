<?xml version="1.0" encoding="UTF-8"?>
<!-- "pulse" waits for a sensor (Active 0), but that does not carry over to
     its instance "pulse2", which has its own Active (the default, 1) and
     starts at once. INSTANCE_NO_EFFECT (a note, made an error by the .args)
     at the source's Active. -->
<Animdef TicksPerSecond="10">
  <Animation Name="pulse" Target="SPATH:MODEL/panel/led1" Active="0" Loop="1">
    <Timeline>0 5 10</Timeline>
    <ColorInterpolator Name="beat">[0 0.2 0] [0 1 0] [0 0.2 0]</ColorInterpolator>
  </Animation>
  <Animation Name="pulse2" Target="SPATH:MODEL/panel/led2" InstanceOf="pulse"/>
  <Sensor Name="power">
    <Condition Target="SPATH:MODEL/panel/power" Event="ONLCLICK"/>
    <Action Target="ANIM:pulse" Type="ACTIVATE"/>
  </Sensor>
</Animdef>
