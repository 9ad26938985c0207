base: default.yaml
methods: [filter]
axes:
  run.speed_kmh: &s [100, 200]
zip:
  - {track.seed: *s, measurement.seed: *s}
set:
  <<: {bridge.spans: 2}
