# Issue 9's study of E's reduced cost: E fixed on a grid around the truth while k and mc are
# calibrated, on two crossings, with the bridge's start held to 1e-4 m (the former fixed value)
# and to 1e-7 m (the default since). results.csv's final_cost against
# estimator.parameter_factors.E is the scan: with 1e-4 it has shelves and two minima, with 1e-7
# it is one parabola whose curvature gives E's std near the Cramer-Rao bound (docs/calibration.md,
# Formulation). The study ran on the weak calibrator (retired since) on 8 modes with the 5e-5
# profile prior; the same scan on the output-error calibrator is one parabola too (the docs' "in
# both formulations"), on 8 modes and that prior, set here.
#   railvbi experiment --config configs/studies/e_scan.yaml --out out/studies/e_scan
base: ../default.yaml
methods: [calibrate]
set:
  calibration.parameters: [k, mc]
  calibration.modes_per_span: 0
  calibration.roughness_sigma_m: 5.0e-5
  estimator.parameter_factors.k: 1
  estimator.parameter_factors.mc: 1
axes:
  calibration.initial_bridge_sigma_m: [1.0e-4, 1.0e-7]
  estimator.parameter_factors.E: [0.96, 0.97, 0.98, 0.99, 1.0, 1.01, 1.02, 1.03, 1.04]
zip:
  - {track.seed: [8500, 8611], measurement.seed: [8577, 8693]}
