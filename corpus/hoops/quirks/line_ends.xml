<?xml version="1.0" encoding="UTF-8"?>
<!-- CRLF line ends (a CR ends nothing in HOOPS, and is harmless after a number), numbers with exponents (C atof), and a CDATA section between elements, which HOOPS skips as a declaration (hoops-mvo-reference.md 1.2-1.4) -->
<Animdef Name="crlf" TicksPerSecond="10">
  <Animation Target="SPATH:MODEL/a" Name="0" Loop="0">
    <Timeline>0 10</Timeline>
    <PosInterpolator Name="0">[0.000000 0.000000 0.000000] [1e1 -2.5E-1 0.000000]</PosInterpolator>
    <SegSwitchInterpolator Name="1">"SPATH:MODEL/f/a" "SPATH:MODEL/f/b"</SegSwitchInterpolator>
  </Animation>
</Animdef>
