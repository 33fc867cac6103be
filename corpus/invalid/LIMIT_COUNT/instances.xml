<?xml version="1.0" encoding="UTF-8"?>
<!-- One animation of 1025 interpolators and 1024 instances of it: each
     instance plays its source's 1025 interpolators on its own target, so
     the document drives 1025 x 1025 = 1050625 channels, more than the
     1048576 (2^20) a player holds. LIMIT_COUNT, at the instance that goes
     past the limit. -->
<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a">
    <Timeline>0</Timeline>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
    <PosInterpolator>[0 0 0]</PosInterpolator>
  </Animation>
  <TargetObject Name="crowd" Path="SPATH:MODEL/crowd">
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
    <Animation InstanceOf="a"/>
  </TargetObject>
</Animdef>
