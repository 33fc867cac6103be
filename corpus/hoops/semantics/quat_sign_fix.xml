<?xml version="1.0" encoding="UTF-8"?>
<!-- HOOPS's quaternion sign fix (hoops-mvo-reference.md 6.9): when it schedules the animation
     it negates each key whose dot product with the key before it (as fixed) is negative, by
     replacing the key, so the replacement loses its modifiers. Here key 2 (dot -0.707107 with
     key 1) becomes [ 0.707107 0 0 0.707107] and loses its l: its segment to key 3 is squad, not
     SLERP. Key 3 has dot 0.707107 with the negated key 2 and stays. Worked out from 6.9's squad
     formulas (a_k from the fixed keys, q_-1 = q_0, q_n = q_n-1; inner slerps falling back to a
     normalised lerp at a dot of 0.95 or more) at s = 0.5: tick 5 (0.379661 -0.041426 -0.041426
     0.923269); tick 10 (0.707107 0 0 0.707107); tick 15 (0.692891 0.271804 0.271804 0.610039);
     quat_sign_fix.play shows the same. -->
<Animdef Name="signs" TicksPerSecond="10" Delay="0">
  <Animation Target="SPATH:MODEL/arm" Name="0" Loop="0" Delay="0">
    <Timeline>0 10 20</Timeline>
    <QuatRotInterpolator Name="0">[b 0.000000 0.000000 0.000000 1.000000] [b 0.707107 0.000000 0.000000 0.707107] [ 0.500000 0.500000 0.500000 0.500000]</QuatRotInterpolator>
  </Animation>
</Animdef>
