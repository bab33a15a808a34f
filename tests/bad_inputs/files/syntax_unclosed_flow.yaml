name: syntax
world: {uavs: 3
