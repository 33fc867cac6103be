<!DOCTYPE Animdef SYSTEM "http://127.0.0.1:9/animdef.dtd">
<Animdef/>
