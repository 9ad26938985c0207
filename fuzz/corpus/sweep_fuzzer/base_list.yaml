base: [a, b]
methods: []
