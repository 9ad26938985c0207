base: default.yaml
methods: [filter]
uniform:
  estimator.parameter_factors.k: [1.2, 0.8]
  estimator.parameter_factors.mc: [1]
  estimator.parameter_factors.E: [a, b]
  estimator.parameter_factors.c: .nan
  nope.key: [0, 1]
