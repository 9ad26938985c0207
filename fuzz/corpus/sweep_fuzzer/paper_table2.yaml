# The paper's Table 2 (section 4.1): example 1, a 4 mm sinusoid of wavelength 10-40 m at
# 50-250 km/h, 5% noise, 5 estimator modes at the paper's fidelity. The paper reports the
# filter's peak error; the smoother and the calibrator (k, mc, E from the right values) are
# railvbi's columns. `railvbi experiment --config configs/paper/table2.yaml --out out/paper/table2`
base: example1.yaml
methods: [filter, smoother, calibrate]
axes:
  track.wavelength_m: [10, 20, 30, 40]
  run.speed_kmh: [50, 100, 150, 200, 250]
