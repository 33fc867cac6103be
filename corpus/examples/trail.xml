<?xml version="1.0" encoding="UTF-8"?>
<!-- A trail following a moving ball: the PosInterpolator rolls the ball
     across the table and round a bend, and the TrailInterpolator, with the
     same keys, draws the way it has come (Type backward: from the first
     key to the ball's position) as a red line in the subsegment "trail"
     of the ball. Look at ticks 0 (ball at [0 1 0], trail one point),
     5 (ball at [2.5 1 1], trail [0 1 0] to it), 10 (ball at the bend,
     [5 1 2]) and 20 (ball at the end, [10 1 0], the whole path drawn).
     The JSON output of hsfanim play lists the trail's points ("trails"). -->
<Animdef TicksPerSecond="10">
  <Animation Name="roll" Target="SPATH:MODEL/table/ball">
    <Timeline>0 10 20</Timeline>
    <PosInterpolator Name="move">[0 1 0] [5 1 2] [10 1 0]</PosInterpolator>
    <TrailInterpolator Name="path" Type="backward" Color="lines = red" Weight="2">[0 1 0] [5 1 2] [10 1 0]</TrailInterpolator>
  </Animation>
</Animdef>
