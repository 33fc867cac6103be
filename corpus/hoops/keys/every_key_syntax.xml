<?xml version="1.0" encoding="UTF-8"?>
<Animdef Name="keys" TicksPerSecond="10">
  <Animation Target="SPATH:MODEL/a" Name="pos" Loop="0" Delay="0">
    <Timeline>0 10 20 30 40 50</Timeline>
    <PosInterpolator Name="0">* [[ea]1.000000 0.000000 0.000000] [b 2.000000 1.000000 0.000000] [d 3.000000 1.000000 0.000000] [f 4.000000 0.000000 0.000000] [fl 5.000000 1.000000 0.000000]</PosInterpolator>
  </Animation>
  <Animation Target="SPATH:MODEL/b" Name="quat" Loop="0" Delay="0">
    <Timeline>0 10 20 30 40</Timeline>
    <QuatRotInterpolator Name="0">[b 0.000000 0.000000 0.000000 1.000000] [ l 0.000000 0.000000 0.382683 0.923880] [[es 2] 0.000000 0.000000 0.707107 0.707107] [[es 1] l 0.000000 0.000000 0.923880 0.382683] [ 0.000000 0.000000 1.000000 0.000000]</QuatRotInterpolator>
  </Animation>
  <Animation Target="SPATH:MODEL/c" Name="axis" Loop="0" Delay="0">
    <Timeline>0 10 20</Timeline>
    <AxisRotInterpolator Name="0">0.000000 [90.000000] 180.000000</AxisRotInterpolator>
    <ScaleInterpolator Name="1">[1.000000 1.000000 1.000000] [l 2.000000 2.000000 2.000000] [1.000000 1.000000 1.000000]</ScaleInterpolator>
  </Animation>
  <Animation Target="SPATH:MODEL/d" Name="star" Loop="0" Delay="0">
    <Timeline>0 10</Timeline>
    <QuatRotInterpolator Name="0">* [ 0.000000 0.707107 0.000000 0.707107]</QuatRotInterpolator>
  </Animation>
</Animdef>
