<?xml version="1.0" encoding="UTF-8"?>
<!-- Extra spins [es 2] on a position key: spins apply to quaternion keys
     only, so the wheel does not turn. MODIFIER_NOT_APPLICABLE, a warning,
     made an error by the .args. -->
<Animdef TicksPerSecond="10">
  <Animation Name="roll" Target="SPATH:MODEL/cart/wheel">
    <Timeline>0 20</Timeline>
    <PosInterpolator Name="along">[[es 2] 0 0 0] [3 0 0]</PosInterpolator>
  </Animation>
</Animdef>
