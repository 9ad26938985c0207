# What calibrating this crossing should find: the truth's parameters and the
# standard deviations of the noise added to the car-body channels (SI).
k: 1.239e+06
mc: 39710
E: 3.795e+10
yc_dd_mps2_sigma: 0.00963998
theta_dd_radps2_sigma: 0.00234207
odometer_scale: 1.01
spiked_samples: 7
lost_samples: 50
