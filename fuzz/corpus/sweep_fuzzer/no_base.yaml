methods: [filter, filter, kalman, [x]]
