base: default.yaml
methods: [filter]
uniform:
  estimator.parameter_factors.k: [-.inf, .inf]
  estimator.parameter_factors.mc: [.nan, .nan]
