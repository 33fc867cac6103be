<?xml version="1.0" encoding="UTF-8"?>
<!-- Follow path (f) on a timeline entry: timeline modifiers shape the
     velocity curve (l, t, b, d, ea); following the path is a position key's
     modifier. MODIFIER_NOT_APPLICABLE, a warning, made an error by the
     .args. -->
<Animdef TicksPerSecond="10">
  <Animation Name="car" Target="SPATH:MODEL/road/car">
    <Timeline>0 [f 20] 40</Timeline>
    <PosInterpolator Name="street">[0 0 0] [5 0 2] [10 0 0]</PosInterpolator>
  </Animation>
</Animdef>
