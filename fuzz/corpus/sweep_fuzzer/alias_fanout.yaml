base: default.yaml
methods: [filter]
set:
  run.speed_table: &c [&b [&a [1, 1, 1, 1], *a, *a, *a], *b, *b, *b]
