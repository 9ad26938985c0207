base: default.yaml
methods: [filter]
zip:
  - {run.speed_kmh: [1, 2], track.seed: [1]}
  - {}
  - 5
