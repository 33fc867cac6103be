<?xml version="1.0" encoding="UTF-8"?>
<!-- A looping animation whose Timeline starts at tick 10 (hoops-mvo-reference.md 6.3).
     HOOPS, worked out by hand: the period is the last tick, 20, measured from tick 0;
     r = T mod 20 (r = 20 at T = 20 itself, as it wraps only past 20); r below 10 applies
     nothing, so the first pass shows the initial x = 0 (not running) and later cycles
     keep the end pose x = 10; from r = 10 to 20 x = r - 10. At the checked ticks:
     T 0 1 2 5 8: x 0 (not running); T 10: 0; 12: 2; 15: 5; 20: 10; 25 (r 5): 10;
     30 (r 10): 0; 40 (r 0): 10; 45 (r 5): 10; 60 (r 0): 10; 75 (r 15): 5; 100 (r 0): 10.
     The SegSwitch is a step interpolator: it shows frames/a through r = 20 and so
     in every dead stretch too; frames/b never shows in a loop (play prints no switch
     state: loop_late_start.xml shows the key added for it). loop_late_start.play shows
     the values above; only its running flag differs in the hold, as the note says. -->
<Animdef Name="late" TicksPerSecond="10" Delay="0">
  <Animation Target="SPATH:MODEL/piston" Name="pump" Loop="1" Delay="0">
    <Timeline>10 20 30</Timeline>
    <PosInterpolator Name="0">[0.000000 0.000000 0.000000] [10.000000 0.000000 0.000000] [10.000000 0.000000 0.000000]</PosInterpolator>
    <SegSwitchInterpolator Name="1">"SPATH:MODEL/frames/a" "SPATH:MODEL/frames/a" "SPATH:MODEL/frames/b"</SegSwitchInterpolator>
  </Animation>
</Animdef>
