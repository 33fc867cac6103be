<?xml version="1.0" encoding="UTF-8"?>
<!-- Extra spins: [es N] adds N full turns to the segment starting at that
     key; [[es 2] l ...] combines two spins with linear SLERP. -->
<Animdef TicksPerSecond="10">
  <Animation Name="coin" Target="SPATH:MODEL/table/coin">
    <Timeline>0 20 40</Timeline>
    <QuatRotInterpolator Name="flip">[[es 2] l 0 0 0 1] [[es 1] 1 0 0 0] [0 0 0 1]</QuatRotInterpolator>
  </Animation>
</Animdef>
