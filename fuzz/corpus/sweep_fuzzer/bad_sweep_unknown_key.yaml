base: ../../../configs/default.yaml
methods: [filter]
axis:
  run.speed_kmh: [200, 250]
