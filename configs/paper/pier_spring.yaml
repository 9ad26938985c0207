# The paper's section 4.2.4: example 2 on piers with a rotational spring of 6.6e9 N m/rad (first
# frequency 5.26 -> 6.46 Hz). kbs 0: the estimators assume simply supported spans (the paper:
# max abs 0.16 mm, peak 9.7%); kbs 1: they model the spring.
base: example2.yaml
methods: [filter, smoother, calibrate]
set: {bridge.pier_rotational_spring_Nmprad: 6.6e9}
axes:
  estimator.parameter_factors.kbs: [0, 1]
