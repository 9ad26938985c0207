base: default.yaml
methods: [filter]
zip: {run.speed_kmh: [1]}
