# The paper's section 4.2.1: example 2 at 250 km/h with 1%, 5% and 10% noise (paper: peak errors
# 0.8%, 2.9%, 7.1%).
base: example2.yaml
methods: [filter, smoother, calibrate]
axes:
  measurement.noise_level: [0.01, 0.05, 0.10]
