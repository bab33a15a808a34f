name: ../../x
world: {uavs: 10, targets: 2, deployment: {groups: 2}}
time: {max_steps: 20}
