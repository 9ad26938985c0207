base: default.yaml
methods: [filter]
