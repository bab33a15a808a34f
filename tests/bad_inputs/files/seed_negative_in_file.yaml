name: numbers
seed: -1
