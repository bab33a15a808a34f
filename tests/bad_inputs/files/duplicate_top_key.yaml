name: first
seed: 3
name: second
