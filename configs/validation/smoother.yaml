# Issue 24's check of the smoother's reported profile stds: the default job (example 2 at
# 250 km/h, full-fidelity truth and estimator) at 5% noise with the estimator's parameters
# right, 50 repetitions each with its own random profile and noise (derived seeds). The smoother
# is the calibrator with every parameter held (one linear solve); its R_std_m come from the
# spectrum prior's posterior, as the calibrator's do. results.md has the share of evaluated knots
# whose detrended error lies within the 68% and 95% intervals.
#   railvbi experiment --config configs/validation/smoother.yaml --out out/validation/smoother
base: ../default.yaml
methods: [filter, smoother]
repeat: 50
seed: 0
set:
  estimator.parameter_factors.k: 1
  estimator.parameter_factors.mc: 1
  estimator.parameter_factors.E: 1
