name: dup
seed: 2
seed: 3
