<?xml version="1.0" encoding="UTF-8"?>
<!-- An Animdef with no content at all: a valid document that animates
     nothing. -->
<Animdef Name="nothing-yet"/>
