base: ../default.yaml
methods: [filter, calibrate]
repeat: 2
axes:
  run.speed_kmh: [200, 250]
