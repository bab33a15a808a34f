name: bom
world:
  uavs: 10
  targets: 2
  deployment: {groups: 2}
