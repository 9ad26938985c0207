base: default.yaml
methods: [filter]
set:
  run.speed_table: &a [*a]
