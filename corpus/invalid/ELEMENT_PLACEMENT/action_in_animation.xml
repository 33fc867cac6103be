<!-- Actions belong inside a Sensor. -->
<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a">
    <Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>
    <Action Target="ANIM:a" Type="RESTART"/>
  </Animation>
</Animdef>
