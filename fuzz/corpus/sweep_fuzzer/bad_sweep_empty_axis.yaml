base: ../../../configs/default.yaml
methods: [filter]
axes:
  run.speed_kmh: []
