base: ../../../configs/default.yaml
methods: [kalman]
