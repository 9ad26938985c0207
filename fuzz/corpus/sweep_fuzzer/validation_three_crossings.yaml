# Issue 9's Monte Carlo validation of the calibrator on three crossings of one track (the
# default job at 150, 200 and 250 km/h, 5% noise, each crossing with its own noise), calibrated
# jointly: 20 repetitions, each with its own random profile and noise (derived seeds) and the
# estimator's k, mc, E drawn in [0.8, 1.2]. results.md has the coverage of the intervals.
#   railvbi experiment --config configs/validation/three_crossings.yaml --out out/validation/three
base: ../default.yaml
methods: [filter, calibrate]
repeat: 20
seed: 0
set:
  run.speeds_kmh: [150, 200, 250]
uniform:
  estimator.parameter_factors.k: [0.8, 1.2]
  estimator.parameter_factors.mc: [0.8, 1.2]
  estimator.parameter_factors.E: [0.8, 1.2]
