base: ../../../configs/default.yaml
methods: [filter]
axes:
  run.sped_kmh: [200, 250]
