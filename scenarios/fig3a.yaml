# Fig. 3a: CETA + JSSCT-APF without communication: three targets fly off in
# different directions from near the swarm; one building stands on a path.
name: fig3a
seed: 1
world:
  uavs: 30
  targets: 3
  deployment:
    kind: clustered
    groups: 3
    centers: [[-15, -10, 30], [15, -10, 30], [0, 18, 30]]
    sigma: 2.5
  target:
    list:
      - {position: [40, 0, 30], velocity: [3, 0, 0]}
      - {position: [-20, 35, 30], velocity: [-1.5, 2.6, 0]}
      - {position: [-20, -35, 30], velocity: [-1.5, -2.6, 0]}
  jammer:
    offset_left: 6
    offset_up: 3
  obstacles:
    - {min: [60, -4, 0], max: [66, 4, 45]}
time:
  max_steps: 3000
association:
  clusterer: ceta
planning:
  planner: jssct
power:
  policy: uniform     # no communication in Fig. 3: power plays no part
engine:
  adapt_gains: false
  trajectory_decimation: 2
