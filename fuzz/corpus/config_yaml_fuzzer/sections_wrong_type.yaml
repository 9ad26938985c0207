vehicle: 1
bridge: [1, 2]
track: text
run: {}
measurement: ~
