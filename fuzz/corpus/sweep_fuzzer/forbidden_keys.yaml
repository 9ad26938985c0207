base: default.yaml
methods: [filter]
axes:
  filter.methods: [[vbi]]
  run.stages: [[filter]]
