name: numbers
world:
  uavs: 99999999999999999999
