# Three UAVs, two targets, per-sub-swarm channels: one sub-swarm has a single
# UAV, so its channel has no link (the engine must not try to solve it).
name: lonely
world:
  uavs: 3
  targets: 2
  deployment:
    kind: clustered
    groups: 2
    centers: [[0, 0, 40], [30, 0, 40]]
    sigma: 1
  target:
    list:
      - {position: [-40, 0, 30], velocity: [0, 1, 0]}
      - {position: [70, 0, 30], velocity: [0, -1, 0]}
time:
  max_steps: 300
channel:
  plan: per_subswarm
power:
  policy: jamfg
