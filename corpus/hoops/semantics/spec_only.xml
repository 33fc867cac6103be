<?xml version="1.0" encoding="UTF-8"?>
<!-- What the specification has and HOOPS does not (hoops-mvo-reference.md 3, 8.3): HOOPS reads
     past these attributes, and silently ignores the action types RESET, RESTART, INFOTEXT and
     LOADURL. Migrated, each gets the value under which the format plays as HOOPS plays: RLoop,
     CurrentTick, AccelTime, DecelTime, IdleOnly and the Delays 0, Rotation and Scale the
     identity, FollowPath 0, Modifiers linear (squad on QuatRot, d on step interpolators), and
     the action types a '$' (user-defined: handed to the host, not acted on). SubTarget, which HOOPS skips, is
     kept. By hand: "swing" moves x from 0 to 2 over ticks 0 to 10, linearly and once (x 1 at
     tick 5, 2 from tick 10 on); the click at tick 3 changes nothing. -->
<Animdef Name="spec" TicksPerSecond="10" Delay="0">
  <TargetObject Name="arm" Path="SPATH:MODEL/arm" Rotation="0 0 0 1" Scale="1 1 1">
    <SubTarget Name="tip" Type="VERTICES" Indices="0 1 2"/>
  </TargetObject>
  <Animation Target="TOB:arm" Name="swing" Loop="0" RLoop="0" CurrentTick="0" AccelTime="0" DecelTime="0">
    <Timeline Modifiers="l">0 10</Timeline>
    <PosInterpolator Name="0" Modifiers="l" FollowPath="0">[0.000000 0.000000 0.000000] [2.000000 0.000000 0.000000]</PosInterpolator>
  </Animation>
  <Sensor Name="s" Active="1" Delay="0">
    <Condition Target="SPATH:MODEL/arm" Event="ONLCLICK" IdleOnly="0"/>
    <Action Target="ANIM:swing" Type="$RESET" Delay="0"/>
    <Action Target="ANIM:swing" Type="$RESTART"/>
    <Action Type="$INFOTEXT" Value="hello"/>
    <Action Type="$LOADURL" Value="http://example.com/"/>
  </Sensor>
</Animdef>
