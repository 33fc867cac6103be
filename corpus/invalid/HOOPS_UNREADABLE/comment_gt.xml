<?xml version="1.0" encoding="UTF-8"?>
<!-- HOOPS skips a comment up to the first unbalanced closing angle bracket
     and reads what follows as markup. The next comment has one. -->
<!-- turn -> stop -->
<Animdef>
  <Animation Name="turn" Target="SPATH:MODEL/knob">
    <Timeline>0 10</Timeline>
    <AxisRotInterpolator Name="twist">0 90</AxisRotInterpolator>
  </Animation>
</Animdef>
