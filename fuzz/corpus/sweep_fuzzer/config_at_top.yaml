base: default.yaml
methods: [filter]
run.speed_kmh: 200
bridge:
  spans: 2
