<!-- A Timeline belongs directly inside an Animation. -->
<Animdef>
  <Sensor Name="s">
    <Condition Target="SPATH:MODEL/button" Event="ONLCLICK"/>
    <Timeline>0 10</Timeline>
  </Sensor>
</Animdef>
