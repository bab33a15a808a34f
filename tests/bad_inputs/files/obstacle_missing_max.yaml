name: obs
world:
  obstacles:
    - {min: [0, 0, 0]}
