# The paper's section 4.2.3: example 2 with one estimator parameter off at a time, by 5% and by
# 25% (k, mc, E, zeta, c) and by 5% (mb); the truth keeps its values. The paper at 25%: max abs
# error 0.48 / 0.40 / 0.42 / 0.09 / 0.22 mm, peak 30.0 / 24.4 / 25.5 / 5.4 / 13.1 % for
# k / mc / E / zeta / c. The calibrator frees k, mc and E; zeta, c and mb stay at the wrong
# value (the calibrator is not told), which shows what an unmodelled error costs it.
base: example2.yaml
methods: [filter, smoother, calibrate]
zip:
  - estimator.parameter_factors.k:    [0.95, 0.75, 1, 1, 1, 1, 1, 1, 1, 1, 1]
    estimator.parameter_factors.mc:   [1, 1, 0.95, 0.75, 1, 1, 1, 1, 1, 1, 1]
    estimator.parameter_factors.E:    [1, 1, 1, 1, 0.95, 0.75, 1, 1, 1, 1, 1]
    estimator.parameter_factors.zeta: [1, 1, 1, 1, 1, 1, 0.95, 0.75, 1, 1, 1]
    estimator.parameter_factors.c:    [1, 1, 1, 1, 1, 1, 1, 1, 0.95, 0.75, 1]
    estimator.parameter_factors.mb:   [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 0.95]
