# Fig. 3b-like: two targets fly at each other; each sub-swarm starts 10 m
# behind its target, so their centroids trail the targets through the crossing.
name: crossing
world:
  uavs: 12
  targets: 2
  deployment:
    kind: clustered
    groups: 2
    centers: [[-70, 0, 30], [70, 0, 30]]
    sigma: 1.5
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
