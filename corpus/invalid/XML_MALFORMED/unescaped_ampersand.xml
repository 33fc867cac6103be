<!-- A raw '&' in an attribute value is not XML; write &amp;. -->
<Animdef Name="fish & chips">
</Animdef>
