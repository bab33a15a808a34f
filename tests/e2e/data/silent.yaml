# Small end-to-end scenario: N = 12, M = 2, no obstacles.
name: silent
world:
  uavs: 12
  targets: 2
  deployment:
    kind: clustered
    groups: 2
    launch_square: 30
    launch_center: [0, 0, 40]
    sigma: 3
  target:
    list:
      - {position: [60, 0, 30], velocity: [1, 0.5, 0]}
      - {position: [-60, 10, 30], velocity: [-1, 0.5, 0]}
  jammer:
    offset_left: 8
    offset_up: 3
channel:
  p_max: 0
time:
  max_steps: 1500
association:
  clusterer: ceta
planning:
  planner: jssct
power:
  policy: jamfg
engine:
  adapt_gains: true
  trajectory_decimation: 5
