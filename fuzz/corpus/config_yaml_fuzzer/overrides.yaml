#set run.speed_kmh=200
#set bridge.spans=3
#set estimator.parameter_factors.k=0.9
#set filter.methods=[vbi, inertial]
#set run.speed_table=[[0, 100], [1, 200]]
bridge:
  spans: 2
