base: default.yaml
methods: [filter]
axes:
zip:
set:
uniform:
