<?xml version="1.0" encoding = "UTF-8"?>
<Animdef Name = "demo" Version = "" Vendor = "" TicksPerSecond = 10 Delay = 0 >
	<Animation Target = "SPATH:MODEL/box/lid" Name = "0" Loop = 0 Delay = 0 >
		<Timeline>
			0 20 40 
		</Timeline>
		<AxisRotInterpolator Name = "0" Modifiers = "[v 1 0 0]" >
			0.000000 45.000000 90.000000 
		</AxisRotInterpolator>
	</Animation>
</Animdef>
