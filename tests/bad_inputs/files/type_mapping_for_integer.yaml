name: types
world:
  uavs: {a: 1}
