base: default.yaml
methods: [filter]
repeat: 0
seed: -1
