<?xml version="1.0" encoding="UTF-8"?>
<!-- Six angles for three ticks: here key j sits at timeline position j/2
     (the specification's second example). HOOPS pairs key i with tick i and
     never reaches the last three. -->
<Animdef>
  <Animation Name="sweep" Target="SPATH:MODEL/radar">
    <Timeline>0 10 20</Timeline>
    <AxisRotInterpolator Name="scan">0 30 60 90 120 150</AxisRotInterpolator>
  </Animation>
</Animdef>
