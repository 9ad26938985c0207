# Issue 9's Monte Carlo validation of the calibrator on one crossing: the default job (example 2
# at 250 km/h, full-fidelity truth and estimator, 8 modes per span) at 1%, 2% and 5% noise, 50
# repetitions each with its own random profile and noise (derived seeds) and the estimator's
# k, mc, E drawn in [0.8, 1.2]. results.md has the coverage of the reported intervals.
#   railvbi experiment --config configs/validation/one_crossing.yaml --out out/validation/one
# Other repetitions: change `seed`.
base: ../default.yaml
methods: [filter, calibrate]
repeat: 50
seed: 0
axes:
  measurement.noise_level: [0.01, 0.02, 0.05]
uniform:
  estimator.parameter_factors.k: [0.8, 1.2]
  estimator.parameter_factors.mc: [0.8, 1.2]
  estimator.parameter_factors.E: [0.8, 1.2]
