<Animdef Name="ok" TicksPerSecond="10">
  <Animation Name="spin" Target="SPATH:MODEL/wheel">
    <Timeline>0 10</Timeline>
    <AxisRotInterpolator Modifiers="[v 0 1 0]">0 360</AxisRotInterpolator>
  </Animation>
</Animdef>
