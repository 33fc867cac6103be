<?xml version="1.0" encoding="UTF-8"?>
<!-- A button that starts an animation when clicked. Both animations are
     inactive (Active 0) until a sensor starts them: clicking the button
     (ONLCLICK) activates "press", which pushes the button in and out; when
     "press" has finished (ONANIMFINISHED), the second sensor activates
     "open", which raises the gate. Play it with button.events, a click at
     tick 2: at tick 0 nothing runs, at 5 the button is pressed in
     (z -0.02), at 10 "press" has finished and "open" starts, at 20 the gate
     is half-way up (y 1) and at 30 fully up (y 2). -->
<Animdef TicksPerSecond="10">
  <TargetObject Name="button" Path="SPATH:MODEL/panel/button"/>
  <TargetObject Name="gate" Path="SPATH:MODEL/yard/gate"/>
  <Animation Name="press" Target="TOB:button" Active="0">
    <Timeline>0 3 8</Timeline>
    <PosInterpolator Name="push">[0 0 0] [0 0 -0.02] [0 0 0]</PosInterpolator>
  </Animation>
  <Animation Name="open" Target="TOB:gate" Active="0">
    <Timeline>0 20</Timeline>
    <PosInterpolator Name="lift">[0 0 0] [0 2 0]</PosInterpolator>
  </Animation>
  <Sensor Name="on_click">
    <Condition Target="TOB:button" Event="ONLCLICK"/>
    <Action Target="ANIM:press" Type="ACTIVATE"/>
  </Sensor>
  <Sensor Name="after_press">
    <Condition Target="ANIM:press" Event="ONANIMFINISHED"/>
    <Action Target="ANIM:open" Type="ACTIVATE"/>
  </Sensor>
</Animdef>
