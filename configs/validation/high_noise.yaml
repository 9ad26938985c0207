# Issue 25's noise levels: the one-crossing validation (the default job at 250 km/h, the
# estimator's k, mc, E drawn in [0.8, 1.2], 50 repetitions each with its own random profile and
# noise) at the paper's 10% and at 20% noise. results.md has the coverage of the reported
# intervals; docs/validation.md shows them beside configs/validation/one_crossing.yaml's 1-5%.
#   railvbi experiment --config configs/validation/high_noise.yaml --out out/validation/high_noise
base: ../default.yaml
methods: [filter, calibrate]
repeat: 50
seed: 0
axes:
  measurement.noise_level: [0.10, 0.20]
uniform:
  estimator.parameter_factors.k: [0.8, 1.2]
  estimator.parameter_factors.mc: [0.8, 1.2]
  estimator.parameter_factors.E: [0.8, 1.2]
