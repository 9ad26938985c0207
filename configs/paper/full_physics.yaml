# Beyond the paper: a full-fidelity truth (the moving contact's kinematics in full: the dampers
# feel the irregularity's rate) identified by estimators at the paper's fidelity and at full
# fidelity, example 2 at 250 km/h with 5% noise.
base: example2.yaml
methods: [filter, smoother, calibrate]
set: {run.fidelity: full}
axes:
  estimator.fidelity: [paper, full]
