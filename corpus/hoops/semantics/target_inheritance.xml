<?xml version="1.0" encoding="UTF-8"?>
<!-- Targets as HOOPS resolves them (hoops-mvo-reference.md 3.4, 7.4, 13.7): it inherits none.
     By hand: "door" moves MODEL/door to x = t / 10 over ticks 0 to 10; its nested "knob" has
     no Target and so moves nothing in HOOPS (the format would move MODEL/door with it, to
     y = t / 5); "lid", inside TargetObject "box", has no Target and moves nothing either;
     "frames" only switches segments named in its keys and needs no target; "key" names an
     HKEY: target, which HOOPS documents but does not implement (7.1), so it moves nothing.
     At tick 5: MODEL/door at (0.5, 0, 0); nothing else moves. -->
<Animdef Name="inherit" TicksPerSecond="10" Delay="0">
  <TargetObject Name="hoops-no-target" Path=""/>
  <TargetObject Name="box" Path="SPATH:MODEL/box" Pivot="[0.000000 0.000000 0.000000]" Collision="0">
    <Animation Name="lid" Loop="0" Delay="0" Target="TOB:hoops-no-target">
      <Timeline>0 10</Timeline>
      <AxisRotInterpolator Name="0" Modifiers="[v 1.000000 0.000000 0.000000]">0.000000 90.000000</AxisRotInterpolator>
    </Animation>
  </TargetObject>
  <Animation Target="TOB:hoops-no-target" Name="key" Loop="0" Delay="0">
    <Timeline>0 10</Timeline>
    <ScaleInterpolator Name="0">[1.000000 1.000000 1.000000] [2.000000 2.000000 2.000000]</ScaleInterpolator>
  </Animation>
  <Animation Target="SPATH:MODEL/door" Name="door" Loop="0" Delay="0">
    <Timeline>0 10</Timeline>
    <PosInterpolator Name="0">[0.000000 0.000000 0.000000] [1.000000 0.000000 0.000000]</PosInterpolator>
    <Animation Name="knob" Loop="0" Target="TOB:hoops-no-target">
      <Timeline>0 10</Timeline>
      <PosInterpolator Name="0">[0.000000 0.000000 0.000000] [0.000000 2.000000 0.000000]</PosInterpolator>
    </Animation>
    <Animation Name="frames" Loop="0">
      <Timeline>0 10</Timeline>
      <SegSwitchInterpolator Name="0">"SPATH:MODEL/frames/a" "SPATH:MODEL/frames/b"</SegSwitchInterpolator>
    </Animation>
  </Animation>
</Animdef>
