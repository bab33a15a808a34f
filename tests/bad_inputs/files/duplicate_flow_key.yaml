name: dup
world: {uavs: 10, uavs: 12}
