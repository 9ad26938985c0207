base: /abs/default.yaml
methods: [filter, filter_no_vbi, inertial, axlebox, smoother, calibrate]
repeat: 3
seed: 18446744073709551615
axes:
  run.speed_kmh: [100, 200]
  track.profile: [sinusoid, spectrum]
zip:
  - {track.seed: [1, 2], measurement.seed: [3, 4]}
  - {bridge.spans: [1, 2, 3], bridge.span_length_m: [10, 20, 30]}
set:
  calibration.parameters: [k, mc]
  run.speed_table: [[0, 100], [1, 200]]
  estimator.parameter_factors: {k: 1}
uniform:
  estimator.parameter_factors.k: [0.8, 1.2]
  estimator.parameter_factors.E: [1, 1]
