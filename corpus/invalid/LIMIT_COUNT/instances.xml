<?xml version="1.0" encoding="UTF-8"?>
<!-- One animation of 363 interpolators and 362 instances of it: each
     instance plays its source's 363 interpolators on its own target, so
     the document drives 363 x 363 = 131769 channels, more than the
     131072 (2^17) a player holds. LIMIT_COUNT, at the instance that goes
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
  </TargetObject>
</Animdef>
