run:
  speed_table: [[0, 100], [1.5, 150], [3, 200]]
  stages: [filter, smoother, calibrate]
filter:
  methods: [vbi, no_vbi, inertial, axlebox]
  measurement_sigma: [0.01, 0.02]
calibration:
  parameters: [k, mc, E, c]
  per_crossing: [k, k]
  prior_sigma: {k: 0.1, Jc: 0}
evaluate:
  range_m: [10, 5]
