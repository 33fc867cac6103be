<?xml version="1.0" encoding="UTF-8"?>
<!-- Attribute values in single quotes, which XML allows. HOOPS knows only
     double quotes and reads such a value up to the next space. -->
<Animdef>
  <Animation Name='spin' Target='SPATH:MODEL/top'>
    <Timeline>0 10</Timeline>
    <AxisRotInterpolator Name="turn">0 360</AxisRotInterpolator>
  </Animation>
</Animdef>
