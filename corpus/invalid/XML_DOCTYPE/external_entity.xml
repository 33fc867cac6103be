<?xml version="1.0"?>
<!DOCTYPE Animdef [ <!ENTITY host SYSTEM "file:///etc/hostname"> ]>
<Animdef Name="&host;"/>
