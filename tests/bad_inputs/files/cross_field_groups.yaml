name: cross
world:
  uavs: 4
  targets: 2
  deployment: {kind: clustered, groups: 6}
