base: !!str 1
methods: !!seq [filter]
repeat: !!int "2"
seed: !!str 7
