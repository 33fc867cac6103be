<?xml version="1.0" encoding="UTF-8"?>
<!-- An animation name of 290 bytes. HOOPS keeps names in buffers of 256
     bytes. -->
<Animdef>
  <Animation Name="a_very_long_name_a_very_long_name_a_very_long_name_a_very_long_name_a_very_long_name_a_very_long_name_a_very_long_name_a_very_long_name_a_very_long_name_a_very_long_name_a_very_long_name_a_very_long_name_a_very_long_name_a_very_long_name_a_very_long_name_a_very_long_name_a_very_long_name_x" Target="SPATH:MODEL/a">
    <Timeline>0 10</Timeline>
    <PosInterpolator Name="move">[0 0 0] [1 0 0]</PosInterpolator>
  </Animation>
</Animdef>
