<?xml version="1.0" encoding="UTF-8"?>
<!-- HOOPS's ACTIVATE (hoops-mvo-reference.md 6.2, 8.3), clicked at tick 10 (activate_restart.events).
     By hand: "slide" (x = t / 2 over 0 to 20) restarts at 10, in the frame of the click: x 0 at
     tick 10 (4 at 8), then x = (t - 10) / 2:
     1 at 12, 2.5 at 15, 5 at 20, 10 from 30 on. "blink" (Active 0) starts at 10 + 5 = 15:
     y = (t - 15) / 10, 0.5 at 20, 1 from 25 on. "spin" loops with period 4 (x = (t mod 4) / 4)
     and HOOPS re-schedules a looping animation at its phase, so the click changes nothing:
     x 0 at 12 (r 12 wraps to 0), 0.75 at 15, 0 at 20, 0.25 at 25; RESTART would give 0.5 at 12. -->
<Animdef Name="restart" TicksPerSecond="10" Delay="0">
  <Animation Target="SPATH:MODEL/slider" Name="slide" Loop="0" Delay="0">
    <Timeline>0 20</Timeline>
    <PosInterpolator Name="0">[0.000000 0.000000 0.000000] [10.000000 0.000000 0.000000]</PosInterpolator>
  </Animation>
  <Animation Target="SPATH:MODEL/lamp" Name="blink" Active="0" Loop="0" Delay="0">
    <Timeline>0 10</Timeline>
    <PosInterpolator Name="0">[0.000000 0.000000 0.000000] [0.000000 1.000000 0.000000]</PosInterpolator>
  </Animation>
  <Animation Target="SPATH:MODEL/fan" Name="spin" Loop="1" Delay="0">
    <Timeline>0 4</Timeline>
    <PosInterpolator Name="0">[0.000000 0.000000 0.000000] [1.000000 0.000000 0.000000]</PosInterpolator>
  </Animation>
  <Sensor Name="again" Active="1">
    <Condition Target="SPATH:MODEL/button" Invert="0" Event="ONLCLICK"/>
    <Action Target="ANIM:slide" Type="RESTART"/>
    <Action Target="ANIM:blink" Type="RESTART" Delay="5"/>
    <Action Target="ANIM:spin" Type="ACTIVATE"/>
  </Sensor>
</Animdef>
