base: ../../../../../../../..//./x/../default.yaml
methods: [smoother]
