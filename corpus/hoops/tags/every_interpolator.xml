<?xml version="1.0" encoding="UTF-8"?>
<Animdef Name="tags" TicksPerSecond="10">
  <TargetObject Name="arm" Path="SPATH:MODEL/robot/arm" Pivot="[0.000000 0.000000 0.000000]" Collision="1"/>
  <Animation Target="TOB:arm" Name="arm" Loop="0" Delay="0">
    <Timeline>0 10 20</Timeline>
    <PosInterpolator Name="p">[0.000000 0.000000 0.000000] [1.000000 0.000000 0.000000] [1.000000 1.000000 0.000000]</PosInterpolator>
    <AxisRotInterpolator Name="a" Modifiers="[v 0.000000 1.000000 0.000000]">0.000000 45.000000 90.000000</AxisRotInterpolator>
    <ScaleInterpolator Name="s">[1.000000 1.000000 1.000000] [2.000000 2.000000 2.000000] [1.000000 1.000000 1.000000]</ScaleInterpolator>
    <ColorInterpolator Name="c" Type="diffuse" GeomType="faces">[1.000000 0.000000 0.000000] [0.000000 1.000000 0.000000] [0.000000 0.000000 1.000000]</ColorInterpolator>
  </Animation>
  <Animation Target="SPATH:MODEL/robot/base" Name="base" Loop="0" Delay="0">
    <Timeline>0 10</Timeline>
    <MatrixInterpolator Name="m">[1.000000 0.000000 0.000000 0.000000 0.000000 1.000000 0.000000 0.000000 0.000000 0.000000 1.000000 0.000000 0.000000 0.000000 0.000000 1.000000] [1.000000 0.000000 0.000000 0.000000 0.000000 1.000000 0.000000 0.000000 0.000000 0.000000 1.000000 0.000000 2.000000 0.000000 0.000000 1.000000]</MatrixInterpolator>
  </Animation>
  <Animation Target="SPATH:MODEL/robot" Name="switches" Loop="0" Delay="0">
    <Timeline>0 10</Timeline>
    <SegSwitchInterpolator Name="sw">"SPATH:MODEL/robot/frames/f1" "SPATH:MODEL/robot/frames/f2"</SegSwitchInterpolator>
    <AttSwitchInterpolator Name="as">"SPATH:MODEL/styles/red" "SPATH:MODEL/styles/blue"</AttSwitchInterpolator>
  </Animation>
  <Animation Target="SPATH:MODEL/robot/tool" Name="move" Loop="0" Delay="0">
    <Timeline>0 10</Timeline>
    <SegMoveInterpolator Name="mv">"SPATH:MODEL/robot/left/tool" "SPATH:MODEL/robot/right/tool"</SegMoveInterpolator>
  </Animation>
  <Animation Target="SPATH:MODEL/copies" Name="copies" Loop="0" Delay="0">
    <Timeline>0 10</Timeline>
    <InstanceCreateInterpolator Name="ic">"SPATH:MODEL/copies/c1$$SPATH:MODEL/library/bolt$$faces = red" "SPATH:MODEL/copies/c2$$SPATH:MODEL/library/bolt$$faces = blue"</InstanceCreateInterpolator>
  </Animation>
  <Animation Target="SPATH:MODEL/blob" Name="morph" Loop="0" Delay="0">
    <Timeline>0 10</Timeline>
    <VertexMorphInterpolator Name="vm">"SPATH:0" [ d "SPATH:1"]</VertexMorphInterpolator>
    <ColorMorphInterpolator Name="cm" UseFIndex="0">"SPATH:0" "SPATH:1"</ColorMorphInterpolator>
  </Animation>
  <Animation Target="SPATH:MODEL/robot/pen" Name="trail" Loop="0" Delay="0">
    <Timeline>0 10</Timeline>
    <TrailInterpolator Name="t" Color="lines = white" Weight="1" Style="----" Type="forward">[0.000000 0.000000 0.000000] [1.000000 0.000000 0.000000]</TrailInterpolator>
  </Animation>
  <Sensor Name="stop" Active="1">
    <Condition Target="ANIM:arm" Invert="0" Event="ONANIMFINISHED"/>
    <Action Target="ANIM:base" Type="DEACTIVATE"/>
  </Sensor>
</Animdef>
