# N = 10000 at the paper's density (benchmark scenario; `swarmtrack repro scale`).
# world.scale.per_group: 20 makes groups = targets = jammers = N / 20 and
# scales the launch square (121.1 m) and the target ring (350 m) by
# sqrt(groups / 5), as the paper's 100 UAVs in 5 groups have them. The
# paper's four buildings stand at 130 m from the centre, inside the scaled
# launch square: they are left out. channel.interference: auto takes the
# interference tree from 5000 UAVs on. Trajectories: every 10-th UAV.
name: large-1e4
seed: 1
world:
  uavs: 10000
  step_length: 0.5
  v_max: 20
  d_max: 10
  scale:
    per_group: 20
    base_groups: 5
  deployment:
    kind: clustered
    launch_square: 121.1
    launch_center: [0, 0, 40]
    sigma: 5.72
  target:
    ring_radius: 350
    altitude: 30
    speed: 3
    heading: random
  jammer:
    offset_left: 6
    offset_up: 3
time:
  slot_duration: 10
  subslots: 100
  slots: 15
  max_steps: 20000      # the scaled ring is sqrt(groups / 5) times farther (seed 1 completes at 16 282)
channel:
  fading: nakagami
  nakagami_m: 2
  plan: shared
  interference: auto
  near_cells: 2
  theta: 1.0
  far_fading: moment_matched
association:
  clusterer: ceta
planning:
  planner: jssct
power:
  policy: jamfg
engine:
  adapt_gains: true
  trajectory_decimation: 100
  trajectory_uav_stride: 10
