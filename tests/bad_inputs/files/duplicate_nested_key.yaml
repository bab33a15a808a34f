name: dup
world:
  uavs: 10
  targets: 2
  uavs: 20
