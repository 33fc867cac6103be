<?xml version="1.0" encoding="UTF-8"?>
<!-- Key modifiers HOOPS reads and ignores (hoops-mvo-reference.md 4.2, 4.4, 4.5): r on quaternion keys
     (relative, not implemented: no effect), and one leading letter of l t b d c on scale and colour keys,
     which HOOPS always plays linearly. By hand, at tick 5: colour (0.5 0.5 0), scale (1.5 1.5 1.5);
     at tick 15: colour (0 0.5 0.5), scale (1.5 1.5 1.5), and the quaternion, one extra spin by 6.9s
     formula (omega = pi/4, phi = pi/2): (0 0.382683 0 -0.92388). -->
<Animdef Name="letters" TicksPerSecond="10">
  <Animation Target="SPATH:MODEL/a" Name="0">
    <Timeline>0 10 20</Timeline>
    <QuatRotInterpolator Name="0">[b r 0.000000 0.000000 0.000000 1.000000] [[es 1] r 0.000000 0.707107 0.000000 0.707107] [ 0.000000 1.000000 0.000000 0.000000]</QuatRotInterpolator>
    <ColorInterpolator Name="1">[1.000000 0.000000 0.000000] [0.000000 1.000000 0.000000] [0.000000 0.000000 1.000000]</ColorInterpolator>
    <ScaleInterpolator Name="2">[1.000000 1.000000 1.000000] [2.000000 2.000000 2.000000] [1.000000 1.000000 1.000000]</ScaleInterpolator>
  </Animation>
</Animdef>
