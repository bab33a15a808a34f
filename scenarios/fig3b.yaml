# Fig. 3b: CETA + JSSCT-APF without communication: two targets fly at each
# other; each sub-swarm starts 70 m behind its target (too far to catch it
# before the crossing), so after the crossing the trigger swaps targets.
name: fig3b
seed: 1
world:
  uavs: 30
  targets: 2
  deployment:
    kind: clustered
    groups: 2
    centers: [[-130, 0, 30], [130, 0, 30]]
    sigma: 3
  target:
    list:
      - {position: [-60, 0, 30], velocity: [3, 0, 0]}
      - {position: [60, 0, 30], velocity: [-3, 0, 0]}
  jammer:
    offset_left: 15
    offset_up: 5
time:
  max_steps: 3000
association:
  clusterer: ceta
planning:
  planner: jssct
power:
  policy: uniform
engine:
  adapt_gains: false
  trajectory_decimation: 2
