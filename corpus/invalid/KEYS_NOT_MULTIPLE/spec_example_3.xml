<?xml version="1.0" encoding="UTF-8"?>
<!-- The specification's third timeline example, marked "Invalid!!" there:
     six rotation values for a timeline of four ticks (0 2 8 12). Six is more
     than four and not a multiple of it, so the keys cannot be placed in
     time: KEYS_NOT_MULTIPLE. The document is valid against the XSD. -->
<Animdef TicksPerSecond="10">
  <Animation Name="example3" Target="SPATH:MODEL/object">
    <Timeline>0 2 8 12</Timeline>
    <AxisRotInterpolator Name="rotation">0 20 40 60 80 100</AxisRotInterpolator>
  </Animation>
</Animdef>
