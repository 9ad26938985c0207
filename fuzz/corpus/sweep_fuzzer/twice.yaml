base: default.yaml
methods: [filter]
axes:
  run.speed_kmh: [1, 2]
set:
  run.speed_kmh: 5
uniform:
  run.speed_kmh: [1, 2]
