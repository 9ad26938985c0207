# The paper's Figs. 5-7 (section 4.1): example 1 (10 m wavelength, 100 km/h, 5% noise) with the
# first 1, 3 and 5 bridge modes per span in the estimators' model (the truth keeps 10).
base: example1.yaml
methods: [filter, smoother, calibrate]
set: {run.modes_per_span: 10}
axes:
  estimator.modes_per_span: [1, 3, 5]
