base: default.yaml
methods: [filter]
---
base: other.yaml
methods: [calibrate]
