<?xml version="1.0" encoding="UTF-8"?>
<!-- CONTINUE in HOOPS (reference 8.3): "slide" is active by default, so HOOPS restarts it (migrated to RESTART); "blink" is dormant (Active = 0), so HOOPS resumes it, as CONTINUE does here (kept). Clicked at tick 15 (continue_restart.events). -->
<Animdef Name="continue" TicksPerSecond="10" Delay="0">
  <Animation Target="SPATH:MODEL/slider" Name="slide" Loop="0" Delay="0">
    <Timeline>0 20</Timeline>
    <PosInterpolator Name="0">[0.000000 0.000000 0.000000] [10.000000 0.000000 0.000000]</PosInterpolator>
  </Animation>
  <Animation Target="SPATH:MODEL/lamp" Name="blink" Active="0" Loop="0" Delay="0">
    <Timeline>0 10</Timeline>
    <PosInterpolator Name="0">[0.000000 0.000000 0.000000] [0.000000 1.000000 0.000000]</PosInterpolator>
  </Animation>
  <Sensor Name="again" Active="1">
    <Condition Target="SPATH:MODEL/button" Invert="0" Event="ONLCLICK"/>
    <Action Target="ANIM:slide" Type="RESTART"/>
    <Action Target="ANIM:blink" Type="CONTINUE"/>
  </Sensor>
</Animdef>
