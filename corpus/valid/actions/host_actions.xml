<?xml version="1.0" encoding="UTF-8"?>
<!-- Actions handed to the host application: INFOTEXT shows a tooltip at the
     mouse position, LOADFILE loads an HSF file into the segment named in its
     Value, LOADURL opens a web page in a separate browser window. -->
<Animdef TicksPerSecond="10">
  <Sensor Name="tooltip">
    <Condition Target="SPATH:MODEL/engine/turbo" Event="ONMOUSEENTER"/>
    <Action Type="INFOTEXT" Value="Turbocharger, 1.8 bar"/>
  </Sensor>
  <Sensor Name="detail">
    <Condition Target="SPATH:MODEL/engine/turbo" Event="ONLCLICK"/>
    <Action Type="LOADFILE" Value="file:parts/turbo_detail.hsf,segment:turbo_detail"/>
  </Sensor>
  <Sensor Name="manual">
    <Condition Target="SPATH:MODEL/engine/manual_icon" Event="ONLCLICK"/>
    <Action Type="LOADURL" Value="https://example.com/manuals/turbo.html"/>
  </Sensor>
</Animdef>
