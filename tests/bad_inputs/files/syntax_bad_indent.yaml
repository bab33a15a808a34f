name: syntax
world:
  uavs: 3
 targets: 2
