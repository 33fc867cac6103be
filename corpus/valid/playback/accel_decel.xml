<?xml version="1.0" encoding="UTF-8"?>
<!-- AccelTime and DecelTime: the tram speeds up smoothly over its first 10
     ticks and slows down over its last 15; together they fit within its 60
     ticks. -->
<Animdef TicksPerSecond="10">
  <Animation Name="tram" Target="SPATH:MODEL/city/tram" AccelTime="10" DecelTime="15">
    <Timeline>0 20 40 60</Timeline>
    <PosInterpolator Name="track">[0 0 0] [20 0 0] [40 0 0] [60 0 0]</PosInterpolator>
  </Animation>
</Animdef>
