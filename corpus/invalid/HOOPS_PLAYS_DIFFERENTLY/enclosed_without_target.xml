<?xml version="1.0" encoding="UTF-8"?>
<!-- An animation enclosed in its TargetObject, with no Target of its own: it
     animates the alias here. HOOPS does not apply the enclosing alias, so
     there it animates nothing. -->
<Animdef>
  <TargetObject Name="lid" Path="SPATH:MODEL/box/lid">
    <Animation Name="open">
      <Timeline>0 10</Timeline>
      <PosInterpolator Name="up">[0 0 0] [0 0.5 0]</PosInterpolator>
    </Animation>
  </TargetObject>
</Animdef>
