# Issue 10's check of the noise estimate (docs/measured-data.md): the one-crossing validation at
# 5% noise with the measurement noise estimated from the data (filter.measurement_sigma_source:
# estimated) instead of taken from the simulation, 50 repetitions: the coverage of the
# calibrator's intervals should be that of one_crossing.yaml at 5%, and results.csv's
# yc_dd_mps2_sigma / theta_dd_radps2_sigma within 10% of the simulated level.
#   railvbi experiment --config configs/validation/estimated_noise.yaml --out out/validation/estimated_noise
base: ../default.yaml
methods: [filter, calibrate]
repeat: 50
seed: 0
set:
  measurement.noise_level: 0.05
  filter.measurement_sigma_source: estimated
uniform:
  estimator.parameter_factors.k: [0.8, 1.2]
  estimator.parameter_factors.mc: [0.8, 1.2]
  estimator.parameter_factors.E: [0.8, 1.2]
