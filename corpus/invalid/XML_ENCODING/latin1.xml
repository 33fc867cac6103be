<?xml version="1.0" encoding="ISO-8859-1"?>
<!-- hsfanim reads UTF-8 only. -->
<Animdef Name="caf&#233;"/>
