base: ""
methods: filter
