base: default.yaml
methods: [filter]
axes:
  run.speed_table: [[[0, 1], [1, 2]], [[0, 3]]]
  track.file: [{a: [1, {b: c}]}, "quoted, text", '', ~]
