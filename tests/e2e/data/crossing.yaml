# Fig. 3b-like: two targets fly at each other; each sub-swarm starts 70 m
# behind its target, too far to catch it before the targets cross, so after
# the crossing each sub-swarm is nearer the other target.
name: crossing
world:
  uavs: 40
  targets: 2
  deployment:
    kind: clustered
    groups: 2
    centers: [[-130, 0, 30], [130, 0, 30]]
    sigma: 2
  target:
    list:
      - {position: [-60, 0, 30], velocity: [3, 0, 0]}
      - {position: [60, 0, 30], velocity: [-3, 0, 0]}
  jammer:
    offset_left: 15
    offset_up: 5
time:
  max_steps: 1200
association:
  clusterer: ceta
planning:
  planner: jssct
power:
  policy: uniform
engine:
  adapt_gains: false
