name: unknown
world:
  uav: 3
