#set noequals
#set =5
#set run.speed_kmh=[1, 2
#set vehicle=3
#set vehicle.body_mass_kg.x=1
#set a..b=1
#set .=1
#set run.speed_kmh=
#set unknown.key=1
#set run.speed_kmh={a: &x [*x]}
