base: default.yaml
methods: [filter]
? [axes]
: 1
axes:
  ? [run.speed_kmh]
  : [1]
  ~: [1]
