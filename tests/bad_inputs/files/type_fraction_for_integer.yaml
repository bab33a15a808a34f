name: types
world:
  uavs: 10.5
