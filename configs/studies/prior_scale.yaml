# Issue 25's study of the profile prior's scale: the one-crossing validation (the default job at
# 250 km/h, the estimator's k, mc, E drawn in [0.8, 1.2], each repetition its own random profile
# and noise, the same ones at every scale) at the paper's 10% noise, with the roughness prior
# from about the track's own second differences (5e-5 m) to ten times the default (5e-3 m).
# A prior that binds (solver.json's roughness_mean_square near 1) biases the profile
# likelihood's parameters: mc low by about 1.3 std at 5e-5 m; from the default 5e-4 m on the
# estimates do not depend on the scale (docs/calibration.md, The profile prior's scale).
#   railvbi experiment --config configs/studies/prior_scale.yaml --out out/studies/prior_scale
base: ../default.yaml
methods: [calibrate]
repeat: 100
seed: 25
set:
  measurement.noise_level: 0.10
  calibration.profile_intervals: false
uniform:
  estimator.parameter_factors.k: [0.8, 1.2]
  estimator.parameter_factors.mc: [0.8, 1.2]
  estimator.parameter_factors.E: [0.8, 1.2]
axes:
  calibration.roughness_sigma_m: [5.0e-5, 1.5e-4, 5.0e-4, 5.0e-3]
