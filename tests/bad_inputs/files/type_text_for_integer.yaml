name: types
world:
  uavs: ten
