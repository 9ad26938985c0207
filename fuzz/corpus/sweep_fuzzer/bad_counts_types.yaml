base: default.yaml
methods: [filter]
repeat: [1]
seed: 1.5
