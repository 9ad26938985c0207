base: default.yaml
methods: [filter]
repeat: 99999999999999999999
seed: 18446744073709551616
