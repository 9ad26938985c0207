base: default.yaml
methods: [filter]
axes: [1, 2]
set: 5
uniform: text
